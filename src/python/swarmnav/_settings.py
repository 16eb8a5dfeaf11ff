"""Keyword arguments as the name=value settings of `swarmnav run --set`."""


def setting_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def as_settings(params):
    return [f"{name}={setting_text(value)}" for name, value in params.items()]


def world_path(world):
    """A world file (str or os.PathLike); None is the built-in case I(a)."""
    return "" if world is None else str(world)
