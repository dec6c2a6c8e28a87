// benderlab unsat: the Chapter 2 unsaturated G0 model.
//   unsat predict SCENE.toml   G0 bounds along a drying-wetting cycle, beside two Bishop-type models
//   unsat case A|B|C|D         the discussion soils of thesis §2.6
//   unsat calibrate ...        kn0 and the meniscus stress from G0 at saturation and at residual saturation
//   unsat fit DATA.csv ...     retention parameters from measured water volumes
#include "analysis_report.hpp"
#include "json_text.hpp"
#include "atomic_file.hpp"
#include "cli_checks.hpp"
#include "command.hpp"
#include "unsat_scene.hpp"
#include "xy_plot.hpp"

#include "benderlab/models/bishop_models.hpp"
#include "benderlab/models/retention_data.hpp"
#include "benderlab/models/retention_fit.hpp"
#include "benderlab/models/unsaturated_cases.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace benderlab::cli {
namespace {

using json = nlohmann::ordered_json;

struct UnsatArgs {
  std::string scene;
  std::string soil;
  std::string data;
  std::string table;
  std::string plots;
  bool json_output = false;
  std::string packing = "simple_cubic";
  double radius_m = 1e-4;
  double g0_sat_pa = 0.0, g0_res_pa = 0.0, cell_pressure_pa = 10e3;
  double theta_saturated = 0.0;
  std::optional<double> theta_residual;
  models::Specimen specimen;
};

models::Packing packing_of(const std::string& name) {
  return name == "body_centred_cubic" ? models::Packing::body_centred_cubic : models::Packing::simple_cubic;
}

json state_json(const models::HydraulicState& s) {
  return {{"suction_pa", s.suction_pa},
          {"degree_of_saturation", s.degree_of_saturation},
          {"intergranular_stress_pa", s.intergranular_stress_pa},
          {"g0_pa", s.g0_pa}};
}

void emit(const UnsatArgs& a, const json& doc, const std::string& text) {
  if (a.json_output) std::cout << json_text(doc) << "\n";
  else std::cout << text;
}

// --- predict ----------------------------------------------------------------------------------

int run_predict(const UnsatArgs& a) {
  const UnsatScene scene = load_unsat_scene(a.scene);
  const auto steps = models::predict_g0_bounds(scene.retention, scene.specimen, scene.g0, scene.schedule);
  const models::UnsaturatedSoil soil{scene.retention, scene.specimen.porosity, scene.g0};
  // The Bishop-type models see the same two calibration points; G0_res at the mid-height suction
  // of the last drying step.
  const double mid = scene.specimen.height_m / 2.0;
  const auto mid_suction = [&](double h) { return models::suction_at_height_pa(scene.specimen, h, mid); };
  const double s_res = mid_suction(scene.schedule.drying_heights_m.back());
  const models::HydraulicState res = models::drying_state(soil, s_res);
  const models::BishopCalibration bc{scene.g0.net_stress_pa, scene.g0_sat_pa, scene.g0_res_pa, s_res,
                                     res.degree_of_saturation, 1.0};
  const auto sawangsuriya = models::fit_sawangsuriya(bc);
  const auto oh_vanapalli = models::fit_oh_vanapalli(bc);

  json rows = json::array();
  std::string csv = "path,reservoir_height_m,suction_bottom_pa,suction_top_pa,sr_bottom,sr_top,g0_lower_pa,"
                    "g0_upper_pa,g0_sawangsuriya_pa,g0_oh_vanapalli_pa\n";
  XySeries dry_lo{"drying, lower bound (bottom)", {}, {}}, dry_hi{"drying, upper bound (top)", {}, {}};
  XySeries wet_lo{"wetting, lower bound (bottom)", {}, {}}, wet_hi{"wetting, upper bound (top)", {}, {}};
  XySeries saw_dry{"Sawangsuriya et al. 2009, drying", {}, {}}, saw_wet{"Sawangsuriya et al. 2009, wetting", {}, {}};
  XySeries ohv_dry{"Oh & Vanapalli 2014, drying", {}, {}}, ohv_wet{"Oh & Vanapalli 2014, wetting", {}, {}};
  for (const auto& st : steps) {
    const bool drying = st.path == models::HydraulicPath::drying;
    const double s_mid = mid_suction(st.reservoir_height_m);
    const models::HydraulicState at_mid =
        drying ? models::drying_state(soil, s_mid)
               : models::wetting_state(soil, mid_suction(scene.schedule.drying_heights_m.back()), s_mid);
    const double g_saw = models::sawangsuriya_g0_pa(sawangsuriya, scene.g0.net_stress_pa, s_mid, at_mid.degree_of_saturation);
    const double g_ohv = models::oh_vanapalli_g0_pa(oh_vanapalli, s_mid, at_mid.degree_of_saturation);
    rows.push_back({{"path", drying ? "drying" : "wetting"},
                    {"reservoir_height_m", st.reservoir_height_m},
                    {"bottom", state_json(st.bottom)},
                    {"top", state_json(st.top)},
                    {"g0_sawangsuriya_pa", g_saw},
                    {"g0_oh_vanapalli_pa", g_ohv}});
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", drying ? "drying" : "wetting", st.reservoir_height_m,
                       st.bottom.suction_pa, st.top.suction_pa, st.bottom.degree_of_saturation,
                       st.top.degree_of_saturation, st.bottom.g0_pa, st.top.g0_pa, g_saw, g_ohv);
    auto& lo = drying ? dry_lo : wet_lo;
    auto& hi = drying ? dry_hi : wet_hi;
    const double top_kpa = st.top.suction_pa / 1e3; // x axis: suction at the specimen top
    lo.x.push_back(top_kpa), lo.y.push_back(st.bottom.g0_pa / 1e6);
    hi.x.push_back(top_kpa), hi.y.push_back(st.top.g0_pa / 1e6);
    auto& saw = drying ? saw_dry : saw_wet;
    auto& ohv = drying ? ohv_dry : ohv_wet;
    saw.x.push_back(top_kpa), saw.y.push_back(g_saw / 1e6);
    ohv.x.push_back(top_kpa), ohv.y.push_back(g_ohv / 1e6);
  }
  // Measured G0 against the bounds of the step at the same path and reservoir height.
  XySeries measured{"measured", {}, {}, true};
  json measured_rows = json::array();
  std::size_t inside = 0;
  for (const auto& m : scene.measured) {
    measured.x.push_back(models::suction_at_height_pa(scene.specimen, m.reservoir_height_m, scene.specimen.height_m) / 1e3);
    measured.y.push_back(m.g0_pa / 1e6);
    json row = {{"path", m.path == models::HydraulicPath::drying ? "drying" : "wetting"},
                {"reservoir_height_m", m.reservoir_height_m},
                {"g0_pa", m.g0_pa}};
    for (const auto& st : steps)
      if (st.path == m.path && std::abs(st.reservoir_height_m - m.reservoir_height_m) < 1e-9) {
        const double lo = std::min(st.bottom.g0_pa, st.top.g0_pa), hi = std::max(st.bottom.g0_pa, st.top.g0_pa);
        row["within_bounds"] = m.g0_pa >= lo && m.g0_pa <= hi;
        row["error_to_nearest_bound_percent"] = m.g0_pa < lo ? 100.0 * (m.g0_pa - lo) / lo : m.g0_pa > hi ? 100.0 * (m.g0_pa - hi) / hi : 0.0;
        inside += m.g0_pa >= lo && m.g0_pa <= hi;
      }
    measured_rows.push_back(std::move(row));
  }
  if (!a.table.empty()) write_file_atomically(a.table, csv);
  if (!a.plots.empty()) {
    std::filesystem::create_directories(a.plots);
    std::vector<XySeries> series{dry_lo, dry_hi, wet_lo, wet_hi, saw_dry, saw_wet, ohv_dry, ohv_wet};
    if (!measured.x.empty()) series.push_back(measured);
    write_xy_plot({scene.title, "suction at the specimen top (kPa)", "G0 (MPa)", series},
                  std::filesystem::path(a.plots) / "g0_bounds.png");
  }
  const json doc = {{"scene", scene.title},
                    {"kn0_n_per_m1_5", scene.g0.kn0},
                    {"meniscus_stress_pa", scene.g0.meniscus_stress_pa},
                    {"g0_sat_pa", scene.g0_sat_pa},
                    {"g0_res_pa", scene.g0_res_pa},
                    {"steps", rows},
                    {"measured", measured_rows}};
  std::string text = fmt::format("{}: kn0 = {:.6g} N/m^1.5, meniscus stress = {:.4g} kPa\n", scene.title,
                                 scene.g0.kn0, scene.g0.meniscus_stress_pa / 1e3);
  if (!scene.measured.empty())
    text += fmt::format("  {} of {} measured G0 inside the model's bounds (at a step of the same path and height)\n", inside,
                        scene.measured.size());
  for (const auto& r : rows)
    text += fmt::format("  {:<8} H = {:6.3f} m  G0 {:7.2f} .. {:7.2f} MPa   (Sawangsuriya {:7.2f}, Oh & Vanapalli {:7.2f})\n",
                        r["path"].get<std::string>(), r["reservoir_height_m"].get<double>(),
                        r["bottom"]["g0_pa"].get<double>() / 1e6, r["top"]["g0_pa"].get<double>() / 1e6,
                        r["g0_sawangsuriya_pa"].get<double>() / 1e6, r["g0_oh_vanapalli_pa"].get<double>() / 1e6);
  emit(a, doc, text);
  return 0;
}

// --- case -------------------------------------------------------------------------------------

models::DiscussionCase discussion_case(const std::string& name) {
  if (name == "A") return models::soil_a();
  if (name == "B") return models::soil_b();
  if (name == "C") return models::soil_c();
  return models::soil_d();
}

int run_case(const UnsatArgs& a) {
  const models::DiscussionCase c = discussion_case(a.soil);
  const auto loop = models::hysteresis_loop(c.soil, c.reversal_suction_pa, 40);
  json points = json::array();
  XySeries g0_dry{"G0 drying", {}, {}}, g0_wet{"G0 wetting", {}, {}};
  XySeries si_dry{"sigma_i drying", {}, {}}, si_wet{"sigma_i wetting", {}, {}};
  XySeries sr_dry{"Sr drying", {}, {}}, sr_wet{"Sr wetting", {}, {}};
  std::string csv = "suction_pa,sr_drying,sr_wetting,sigma_i_drying_pa,sigma_i_wetting_pa,g0_drying_pa,g0_wetting_pa\n";
  bool wetting_stiffer = true, monotonic = true;
  double previous = -1.0;
  for (const auto& p : loop) {
    points.push_back({{"suction_pa", p.suction_pa}, {"drying", state_json(p.drying)}, {"wetting", state_json(p.wetting)}});
    csv += fmt::format("{},{},{},{},{},{},{}\n", p.suction_pa, p.drying.degree_of_saturation, p.wetting.degree_of_saturation,
                       p.drying.intergranular_stress_pa, p.wetting.intergranular_stress_pa, p.drying.g0_pa, p.wetting.g0_pa);
    const double s_kpa = p.suction_pa / 1e3;
    g0_dry.x.push_back(s_kpa), g0_dry.y.push_back(p.drying.g0_pa / 1e6);
    g0_wet.x.push_back(s_kpa), g0_wet.y.push_back(p.wetting.g0_pa / 1e6);
    si_dry.x.push_back(s_kpa), si_dry.y.push_back(p.drying.intergranular_stress_pa / 1e3);
    si_wet.x.push_back(s_kpa), si_wet.y.push_back(p.wetting.intergranular_stress_pa / 1e3);
    sr_dry.x.push_back(s_kpa), sr_dry.y.push_back(p.drying.degree_of_saturation);
    sr_wet.x.push_back(s_kpa), sr_wet.y.push_back(p.wetting.degree_of_saturation);
    // Same suction, both paths: the thesis' comparison (endpoints coincide by construction).
    if (p.suction_pa > 0.0 && p.suction_pa < c.reversal_suction_pa && p.wetting.g0_pa < p.drying.g0_pa) wetting_stiffer = false;
    if (p.drying.g0_pa < previous) monotonic = false;
    previous = p.drying.g0_pa;
  }
  if (!a.table.empty()) write_file_atomically(a.table, csv);
  if (!a.plots.empty()) {
    std::filesystem::create_directories(a.plots);
    const std::filesystem::path dir(a.plots);
    const std::string title = fmt::format("soil {}: {}", c.name, c.description);
    write_xy_plot({title, "suction (kPa)", "G0 (MPa)", {g0_dry, g0_wet}}, dir / fmt::format("soil_{}_g0.png", c.name));
    write_xy_plot({title, "suction (kPa)", "intergranular stress (kPa)", {si_dry, si_wet}},
                  dir / fmt::format("soil_{}_intergranular_stress.png", c.name));
    write_xy_plot({title, "suction (kPa)", "degree of saturation", {sr_dry, sr_wet}},
                  dir / fmt::format("soil_{}_retention.png", c.name));
  }
  const json doc = {{"soil", std::string(c.name)},
                    {"description", std::string(c.description)},
                    {"stiffer_on_wetting", wetting_stiffer},
                    {"monotonic_on_drying", monotonic},
                    {"points", points}};
  emit(a, doc,
       fmt::format("soil {} ({}): {} on wetting, G0 {} along drying\n", c.name, c.description,
                   wetting_stiffer ? "stiffer" : "softer", monotonic ? "monotonic" : "non-monotonic"));
  return 0;
}

// --- calibrate --------------------------------------------------------------------------------

int run_calibrate(const UnsatArgs& a) {
  const auto m = models::calibrate_microscale_g0(packing_of(a.packing), a.radius_m, a.g0_sat_pa, a.g0_res_pa, a.cell_pressure_pa);
  const json doc = {{"packing", a.packing}, {"radius_m", a.radius_m}, {"kn0_n_per_m1_5", m.kn0},
                    {"meniscus_stress_pa", m.meniscus_stress_pa}};
  emit(a, doc,
       fmt::format("{} packing, r = {} m: kn0 = {:.6g} kN/m^1.5, meniscus stress = {:.4g} kPa (eq. 2.30-2.34)\n",
                   a.packing, a.radius_m, m.kn0 / 1e3, m.meniscus_stress_pa / 1e3));
  return 0;
}

// --- fit --------------------------------------------------------------------------------------

json estimate_json(const models::Estimate& e) { return {{"value", e.value}, {"standard_error", finite_or_null(e.standard_error)}}; }

int run_fit(const UnsatArgs& a) {
  const models::RetentionData data = models::read_retention_csv(a.data, a.specimen);
  models::DryingFitOptions options;
  options.fixed_theta_residual = a.theta_residual;
  const auto drying = models::fit_main_drying(a.specimen, a.theta_saturated, data.drying, options);
  json doc = {{"drying",
               {{"alpha_per_kpa", estimate_json({drying.alpha_per_pa.value * 1e3, drying.alpha_per_pa.standard_error * 1e3})},
                {"n", estimate_json(drying.n)},
                {"theta_residual", estimate_json(drying.theta_residual)},
                {"points", drying.quality.points},
                {"residual_rms_m3", drying.quality.residual_rms_m3}}}};
  std::string text = fmt::format("main drying (eq. 2.3): alpha = {:.4g} +- {:.2g} 1/kPa, n = {:.4g} +- {:.2g}, "
                                 "theta_R = {:.4g} +- {:.2g} ({} points, RMS {:.3g} m3)\n",
                                 drying.alpha_per_pa.value * 1e3, drying.alpha_per_pa.standard_error * 1e3, drying.n.value,
                                 drying.n.standard_error, drying.theta_residual.value, drying.theta_residual.standard_error,
                                 drying.quality.points, drying.quality.residual_rms_m3);
  std::optional<models::RetentionModel> model;
  if (!data.wetting.empty()) {
    const auto wetting = models::fit_main_wetting(a.specimen, drying, models::wetting_start(data), data.wetting);
    doc["wetting"] = {{"alpha_per_kpa", estimate_json({wetting.alpha_per_pa.value * 1e3, wetting.alpha_per_pa.standard_error * 1e3})},
                      {"n", estimate_json(wetting.n)},
                      {"s_star_kpa", estimate_json({wetting.wetting_shift_pa.value / 1e3, wetting.wetting_shift_pa.standard_error / 1e3})},
                      {"points", wetting.quality.points},
                      {"residual_rms_m3", wetting.quality.residual_rms_m3}};
    text += fmt::format("main wetting (eq. 2.4): alpha = {:.4g} +- {:.2g} 1/kPa, n = {:.4g} +- {:.2g}, s* = {:.4g} +- {:.2g} kPa "
                        "({} points, RMS {:.3g} m3)\n",
                        wetting.alpha_per_pa.value * 1e3, wetting.alpha_per_pa.standard_error * 1e3, wetting.n.value,
                        wetting.n.standard_error, wetting.wetting_shift_pa.value / 1e3,
                        wetting.wetting_shift_pa.standard_error / 1e3, wetting.quality.points, wetting.quality.residual_rms_m3);
    model = models::retention_model(drying, wetting);
  }
  if (!a.plots.empty() && model) {
    std::filesystem::create_directories(a.plots);
    XySeries dry{"main drying (eq. 2.3)", {}, {}}, wet{"main wetting (eq. 2.4)", {}, {}};
    for (int i = 0; i <= 100; ++i) {
      const double s = 20e3 * i / 100.0;
      dry.x.push_back(s / 1e3), dry.y.push_back(models::main_drying_theta(*model, s));
      wet.x.push_back(s / 1e3), wet.y.push_back(models::main_wetting_theta(*model, s));
    }
    XySeries md{"measured, drying (mid-height suction)", {}, {}, true}, mw{"measured, wetting (mid-height suction)", {}, {}, true};
    const double v = models::total_volume_m3(a.specimen);
    for (const auto& m : data.drying)
      md.x.push_back(models::suction_at_height_pa(a.specimen, m.reservoir_height_m, a.specimen.height_m / 2) / 1e3),
          md.y.push_back(m.water_volume_m3 / v);
    for (const auto& m : data.wetting)
      mw.x.push_back(models::suction_at_height_pa(a.specimen, m.reservoir_height_m, a.specimen.height_m / 2) / 1e3),
          mw.y.push_back(m.water_volume_m3 / v);
    write_xy_plot({"water retention", "suction (kPa)", "volumetric water content", {dry, wet, md, mw}},
                  std::filesystem::path(a.plots) / "retention.png");
  }
  emit(a, doc, text);
  return 0;
}

void add_output_options(CLI::App& app, UnsatArgs& a) {
  app.add_flag("--json", a.json_output, "Print one JSON object on stdout");
  app.add_option("--table", a.table, "Write the results as CSV to this path");
  app.add_option("--plots", a.plots, "Write PNG plots into this folder");
}

} // namespace

Command unsat_command() {
  return {"unsat", "The Chapter 2 unsaturated G0 model: predict, discussion cases, calibrate, fit retention",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<UnsatArgs>();
            auto chosen = std::make_shared<std::function<int(const UnsatArgs&)>>();
            sub.require_subcommand(1);

            auto* predict = sub.add_subcommand("predict", "G0 bounds along a drying-wetting cycle from a scene file");
            predict->add_option("scene", a->scene, "Scene file (experiments/unsat/*.toml)")->required()->check(CLI::ExistingFile);
            add_output_options(*predict, *a);
            predict->callback([chosen] { *chosen = run_predict; });

            auto* soil = sub.add_subcommand("case", "A discussion soil of thesis §2.6");
            soil->add_option("soil", a->soil, "A, B (narrow/wide retention), C, D (meniscus stress 30/5 kPa)")
                ->required()
                ->check(CLI::IsMember({"A", "B", "C", "D"}));
            add_output_options(*soil, *a);
            soil->callback([chosen] { *chosen = run_case; });

            auto* cal = sub.add_subcommand("calibrate", "kn0 and meniscus stress from G0 at saturation and residual saturation");
            cal->add_option("--g0-sat", a->g0_sat_pa, "G0 at saturation (Pa)")->required()->check(positive_finite);
            cal->add_option("--g0-res", a->g0_res_pa, "G0 at residual saturation (Pa)")->required()->check(positive_finite);
            cal->add_option("--cell-pressure", a->cell_pressure_pa, "Net confining stress (Pa)")->check(positive_finite)->capture_default_str();
            cal->add_option("--radius", a->radius_m, "Equivalent particle radius D50/2 (m)")->check(positive_finite)->capture_default_str();
            cal->add_option("--packing", a->packing, "simple_cubic or body_centred_cubic")
                ->check(CLI::IsMember({"simple_cubic", "body_centred_cubic"}))
                ->capture_default_str();
            cal->add_flag("--json", a->json_output, "Print one JSON object on stdout");
            cal->callback([chosen] { *chosen = run_calibrate; });

            auto* fit = sub.add_subcommand("fit", "Retention parameters from measured water volumes (CSV)");
            fit->add_option("data", a->data, "CSV: reservoir_height_m (or suction_kpa), water_volume_m3 (or mass), path")
                ->required()
                ->check(CLI::ExistingFile);
            fit->add_option("--theta-saturated", a->theta_saturated, "Volumetric water content at saturation")->required()->check(positive_finite);
            fit->add_option("--theta-residual", a->theta_residual, "Hold the residual water content at this value");
            fit->add_option("--height", a->specimen.height_m, "Specimen height (m)")->check(positive_finite)->capture_default_str();
            fit->add_option("--diameter", a->specimen.diameter_m, "Specimen diameter (m)")->check(positive_finite)->capture_default_str();
            fit->add_option("--porosity", a->specimen.porosity, "Specimen porosity")->check(positive_finite)->capture_default_str();
            add_output_options(*fit, *a);
            fit->callback([chosen] { *chosen = run_fit; });

            return [a, chosen] { return (*chosen)(*a); };
          }};
}

} // namespace benderlab::cli
