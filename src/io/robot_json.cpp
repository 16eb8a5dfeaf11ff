#include "io/robot_json.hpp"

#include <filesystem>

#include "io/json_reader.hpp"

namespace swarmnav {

namespace {
using namespace json_read;

// an object of numbers: each key present sets its field, unknown keys are refused
void read_numbers(const Field& f, std::initializer_list<std::pair<const char*, double*>> keys) {
  Object o(f);
  for (const auto& [key, out] : keys)
    if (o.has(key)) *out = number(o.field(key));
  o.finish();
}
}  // namespace

RobotDef parse_robot(std::string_view text, const std::string& source) {
  const json root = json_read::parse(text, source);
  Object o(Field{root, "", source});
  RobotDef r;
  r.name = string(o.required("name"));
  if (r.name.empty()) o.field("name").fail("must not be empty");
  if (o.has("description")) string(o.field("description"));
  if (o.has("chassis"))
    read_numbers(o.field("chassis"), {{"length", &r.chassis_length}, {"width", &r.chassis_width}, {"height", &r.chassis_height},
                                      {"mass", &r.chassis_mass}, {"clearance", &r.clearance},
                                      {"offset", &r.chassis_offset}});
  if (o.has("wheel"))
    read_numbers(o.field("wheel"), {{"radius", &r.wheel_radius}, {"width", &r.wheel_width}, {"mass", &r.wheel_mass},
                                    {"track", &r.track}, {"friction", &r.wheel_friction}});
  if (o.has("caster")) read_numbers(o.field("caster"), {{"radius", &r.caster_radius}, {"friction", &r.caster_friction}});
  if (o.has("motor"))
    read_numbers(o.field("motor"), {{"max_speed", &r.max_speed}, {"max_turn_rate", &r.max_turn_rate},
                                    {"max_wheel_torque", &r.max_wheel_torque}, {"no_load_speed", &r.no_load_speed}, {"max_accel", &r.max_accel},
                                    {"max_turn_accel", &r.max_turn_accel}});
  if (o.has("encoder")) read_numbers(o.field("encoder"), {{"ticks", &r.encoder_ticks}});
  if (o.has("controller"))
    read_numbers(o.field("controller"), {{"rate", &r.command_rate}, {"latency", &r.command_latency}});
  if (o.has("mesh")) r.mesh = string(o.field("mesh"));
  o.finish();
  if (auto e = validate(r)) throw InputError(source, *e);
  return r;
}

RobotDef load_robot(const std::string& path) {
  RobotDef r = parse_robot(json_read::read_text(path), path);
  // the mesh is named relative to the model file; a missing one is an error here, not at draw time
  if (!r.mesh.empty()) {
    const std::filesystem::path mesh = std::filesystem::path(path).parent_path() / r.mesh;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(mesh, ec))
      throw InputError(path, "mesh", "no such file: " + printable(mesh.string()));
    r.mesh = mesh.string();
  }
  return r;
}

RobotDef robot_for(const std::string& path) {
  return path.empty() ? parse_robot(embedded_default_robot(), kEmbeddedRobotSource) : load_robot(path);
}

}  // namespace swarmnav
