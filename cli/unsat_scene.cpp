#include "unsat_scene.hpp"

#include <toml++/toml.h>

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

namespace benderlab::cli {
namespace {

struct SceneReader {
  std::string file;
  const toml::table& root;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(file + ": " + where + ": " + what);
  }

  const toml::table& table(const char* name) const {
    const toml::table* t = root[name].as_table();
    if (!t) fail(fmt::format("[{}]", name), "table missing");
    return *t;
  }

  std::optional<double> optional_number(const toml::table& t, const char* table_name, const char* key) const {
    const toml::node* node = t.get(key);
    if (!node) return std::nullopt;
    const auto v = node->value<double>();
    if (!v || !std::isfinite(*v))
      fail(fmt::format("[{}] {} (line {})", table_name, key, node->source().begin.line), "expected a finite number");
    return v;
  }

  double number(const toml::table& t, const char* table_name, const char* key) const {
    const auto v = optional_number(t, table_name, key);
    if (!v) fail(fmt::format("[{}] {}", table_name, key), "missing");
    return *v;
  }

  std::vector<double> numbers(const toml::table& t, const char* table_name, const char* key) const {
    const toml::array* a = t.get_as<toml::array>(key);
    if (!a) fail(fmt::format("[{}] {}", table_name, key), "expected an array of numbers");
    std::vector<double> out;
    for (const auto& element : *a) {
      const auto v = element.value<double>();
      if (!v) fail(fmt::format("[{}] {} (line {})", table_name, key, element.source().begin.line), "expected a number");
      out.push_back(*v);
    }
    return out;
  }
};

models::Packing packing_named(const SceneReader& r, const toml::table& t) {
  const std::string name = t["packing"].value_or(std::string("simple_cubic"));
  if (name == "simple_cubic" || name == "sc") return models::Packing::simple_cubic;
  if (name == "body_centred_cubic" || name == "bcc") return models::Packing::body_centred_cubic;
  r.fail("[model] packing", "expected \"simple_cubic\" or \"body_centred_cubic\", found \"" + name + "\"");
}

} // namespace

UnsatScene load_unsat_scene(const std::filesystem::path& path) {
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(fmt::format("{}:{}:{}: {}", path.string(), e.source().begin.line,
                                         e.source().begin.column, e.description()));
  }
  const SceneReader r{path.string(), root};
  UnsatScene scene;
  scene.title = root["title"].value_or(path.stem().string());

  const auto& sp = r.table("specimen");
  scene.specimen.height_m = r.number(sp, "specimen", "height_m");
  scene.specimen.diameter_m = r.number(sp, "specimen", "diameter_m");
  scene.specimen.porosity = r.number(sp, "specimen", "porosity");

  // Suctions as the thesis prints them (kPa), converted here.
  const auto& wr = r.table("retention");
  scene.retention.drying = {r.number(wr, "retention", "alpha_drying_per_kpa") / 1e3, r.number(wr, "retention", "n_drying")};
  scene.retention.wetting = {r.number(wr, "retention", "alpha_wetting_per_kpa") / 1e3, r.number(wr, "retention", "n_wetting")};
  scene.retention.wetting_shift_pa = 1e3 * r.number(wr, "retention", "s_star_kpa");
  scene.retention.theta_residual = r.number(wr, "retention", "theta_residual");
  scene.retention.theta_saturated = r.number(wr, "retention", "theta_saturated");

  const auto& m = r.table("model");
  const models::Packing packing = packing_named(r, m);
  const double radius = r.number(m, "model", "radius_m");
  const double cell_pressure = r.number(m, "model", "cell_pressure_pa");
  const auto kn0 = r.optional_number(m, "model", "kn0_n_per_m1_5");
  if (kn0) {
    scene.g0 = {packing, radius, *kn0, r.number(m, "model", "meniscus_stress_pa"), cell_pressure};
    scene.g0_sat_pa = models::packing_g0(packing, radius, *kn0, cell_pressure);
    scene.g0_res_pa = models::packing_g0(packing, radius, *kn0, cell_pressure + scene.g0.meniscus_stress_pa);
  } else {
    scene.g0_sat_pa = r.number(m, "model", "g0_sat_pa");
    scene.g0_res_pa = r.number(m, "model", "g0_res_pa");
    try {
      scene.g0 = models::calibrate_microscale_g0(packing, radius, scene.g0_sat_pa, scene.g0_res_pa, cell_pressure);
    } catch (const std::invalid_argument& e) {
      r.fail("[model]", e.what());
    }
  }

  const auto& p = r.table("path");
  scene.schedule.drying_heights_m = r.numbers(p, "path", "drying_reservoir_heights_m");
  scene.schedule.wetting_heights_m = r.numbers(p, "path", "wetting_reservoir_heights_m");

  if (const toml::array* measured = root["measured"].as_array()) {
    for (const auto& row : *measured) {
      const toml::table* t = row.as_table();
      if (!t) r.fail("[[measured]]", "expected tables with path, reservoir_height_m and g0_pa");
      const std::string kind = (*t)["path"].value_or(std::string());
      if (kind != "drying" && kind != "wetting")
        r.fail(fmt::format("[[measured]] path (line {})", row.source().begin.line), "expected \"drying\" or \"wetting\"");
      scene.measured.push_back({kind == "drying" ? models::HydraulicPath::drying : models::HydraulicPath::wetting,
                                r.number(*t, "measured", "reservoir_height_m"), r.number(*t, "measured", "g0_pa")});
    }
  }
  return scene;
}

} // namespace benderlab::cli
