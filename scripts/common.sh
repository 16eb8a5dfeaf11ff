# shared by scripts/demo and scripts/test: install what is missing, configure, build (Release)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SWARMNAV_BUILD_DIR:-$root/build}"

install_packages() {
  # the one list of Debian packages, scripts/packages.txt (or the list given); install only
  # the missing ones
  local list="${1:-$root/scripts/packages.txt}"
  local missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done < "$list"
  ((${#missing[@]} == 0)) && return 0
  echo "installing: ${missing[*]}" >&2
  local sudo=()
  [[ $(id -u) -ne 0 ]] && sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}" ||
    { "${sudo[@]}" apt-get update && "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; }
}

# build [TARGET] [cmake -D options...]: everything, or one target ("all" for everything)
build() {
  local target="${1:-all}"
  shift || true
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$build_dir" -j"$(nproc)" --target "$target"
}

# install_python_package: the swarmnav Python package (built in $build_dir/python) into the
# site directory of Debian's python3 (cmake --install: /usr/local/lib/python3.X/dist-packages),
# and of every other python3 on PATH of the same version (pyenv's, say), so that a plain
# `python3 -c "import swarmnav"` works; without the rights for it, says how to use PYTHONPATH
install_python_package() {
  [[ -f "$build_dir/python/swarmnav/__init__.py" ]] || return 0
  if ! cmake --install "$build_dir" --component python >/dev/null 2>&1; then
    echo "python: not installed (no write access); use PYTHONPATH=$build_dir/python" >&2
    return 0
  fi
  local built site py version
  built="$(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
  local installed="/usr/local/lib/python$built/dist-packages/swarmnav"
  echo "python: swarmnav installed in $installed" >&2
  for py in $(which -a python3 | xargs -n1 realpath | sort -u); do
    version="$("$py" -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)" || continue
    site="$("$py" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
    [[ "$version" == "$built" && "$site" != "$(dirname "$installed")" && -w "$site" ]] || continue
    rm -rf "$site/swarmnav" && cp -r "$installed" "$site/swarmnav"
    echo "python: and in $site/swarmnav (for $py)" >&2
  done
}
