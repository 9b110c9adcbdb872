// flextune identify geometric|dynamic|modal DATA.csv [--base ROBOT.json] [--out ROBOT.json] [--id ID] [--json]
// flextune identify generate geometric|dynamic|modal --out DATA.csv [--seed N] [--base ROBOT.json]
// Identification of the robot model from measurements (paper sections 2.3
// and 2.4; docs/identification.md), and the synthetic data generator.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "flextune/api/identification_csv.hpp"
#include "flextune/api/identification_json.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/identification/measurement_generator.hpp"
#include "preset_paths.hpp"

namespace flextune::cli {
namespace {

struct IdentifyOptions {
  std::string kind;       // geometric, dynamic, modal
  std::string data_path;
  std::string base_path;  // empty: presets/robots/scara-s600.json
  std::string out_path;
  std::string robot_id;
  bool json = false;
  std::vector<double> torque_constant;  // dynamic: K1 K2 (N m/A)
  identification::DynamicSettings dynamic;
  std::size_t points = api::kDefaultIdentificationPoints;
  // generate
  std::string generate_kind;
  std::uint64_t seed = 1;
  double sample_period_s = 2e-3;
};

/// The file at `path`, named `field` in errors (DATA, --base).
std::string read_text(const std::string& path, const std::string& field = "DATA") {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ValidationError(field, path, "cannot be opened for reading");
  // Refuse an oversized file before reading it (a 216 MB file took 6.2 s
  // and 417 MiB to be refused after the read). A file whose size is not
  // known (a pipe) is read and checked by the CSV reader.
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > api::IdentificationCsvLimits::kMaxBytes) {
    throw ValidationError(field, path + ": " + std::to_string(size) + " bytes",
                          "must be at most " + std::to_string(api::IdentificationCsvLimits::kMaxBytes) + " bytes");
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot open " + path + " for writing");
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

RobotParameters base_robot(const IdentifyOptions& o) {
  const std::string path = o.base_path.empty() ? (robots_directory() / "scara-s600.json").string() : o.base_path;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(path, "--base"));
  } catch (const nlohmann::json::parse_error& e) {
    throw ValidationError("--base", path, std::string("must be a JSON robot file: ") + e.what());
  }
  return api::robot_from_json(j, "base robot");
}

void print_estimate(const nlohmann::json& e) {
  const auto text = [](const nlohmann::json& v) { return v.is_number() ? format_number(v.get<double>()) : std::string("null"); };
  std::printf("  %-34s %16s  +- %s\n", e["name"].get<std::string>().c_str(), text(e["value"]).c_str(),
              text(e["sigma"]).c_str());
}

void print_statistics(const char* what, const nlohmann::json& s, const char* unit) {
  std::printf("  %-34s mean %s, standard deviation %s, mean |r| %s, max |r| %s %s (%s values)\n", what,
              format_number(s["mean"].get<double>()).c_str(), format_number(s["standard_deviation"].get<double>()).c_str(),
              format_number(s["mean_abs"].get<double>()).c_str(), format_number(s["max_abs"].get<double>()).c_str(), unit,
              std::to_string(s["count"].get<std::size_t>()).c_str());
}

void print_summary(const nlohmann::json& r) {
  const std::string kind = r["kind"];
  std::cout << "Identification (" << kind << "), base robot " << r["base_robot"].get<std::string>() << "\n\nEstimates (value +- standard deviation, SI units):\n";
  for (const auto& e : r["estimates"]) print_estimate(e);
  if (kind == "geometric") {
    std::cout << "\nFit:\n";
    std::printf("  plane: rms distance %s m\n", format_number(r["plane"]["rms_distance_m"].get<double>()).c_str());
    for (const auto& c : r["circles"]) {
      std::printf("  %s: radius %s m, rms residual %s m (algebraic start: radius %s m)\n",
                  c["set"].get<std::string>().c_str(), format_number(c["radius_m"].get<double>()).c_str(),
                  format_number(c["rms_residual_m"].get<double>()).c_str(),
                  format_number(c["algebraic_radius_m"].get<double>()).c_str());
    }
    print_statistics("circle points |p - p(eq. 1)|:", r["circle_point_errors_m"], "m");
    if (r["validation"]["statistics_m"]["count"].get<std::size_t>() > 0) {
      print_statistics("validation |p - p(eq. 1)|:", r["validation"]["statistics_m"], "m");
    }
  } else if (kind == "dynamic") {
    std::cout << "\nDry friction from the low-speed motions:\n";
    for (const auto& e : r["dry_friction_estimates"]) print_estimate(e);
    std::printf("\nTorque residual over %zu equations (regressor condition number %s):\n",
                r["equations"].get<std::size_t>(), format_number(r["condition_number"].get<double>()).c_str());
    print_statistics("joint 1:", r["residual_N_m"]["joint1"], "N m");
    print_statistics("joint 2:", r["residual_N_m"]["joint2"], "N m");
    print_statistics("both joints:", r["residual_N_m"]["all"], "N m");
    print_statistics("both, filtered torque:", r["residual_N_m"]["filtered"], "N m");
  } else {
    std::cout << "\nFitted against measured frequencies (eq. 4):\n";
    std::printf("  %10s %12s %12s %12s %12s\n", "q2 (deg)", "measured f1", "fitted f1", "measured f2", "fitted f2");
    for (const auto& row : r["rows"]) {
      std::printf("  %10s %12.3f %12.3f %12.3f %12.3f\n", format_number(row["q2_deg"].get<double>()).c_str(),
                  row["measured_Hz"][0].get<double>(), row["fitted_Hz"][0].get<double>(),
                  row["measured_Hz"][1].get<double>(), row["fitted_Hz"][1].get<double>());
    }
    print_statistics("fitted - measured:", r["residual_Hz"], "Hz");
    if (r.contains("damping")) {
      std::printf("  damping from c = 2 zeta sqrt(k a_jj) at q2 = %s deg, a11 = %s, a22 = %s kg m^2\n",
                  format_number(r["damping"]["q2_deg"].get<double>()).c_str(),
                  format_number(r["damping"]["inertia_kg_m2"][0].get<double>()).c_str(),
                  format_number(r["damping"]["inertia_kg_m2"][1].get<double>()).c_str());
    }
  }
  if (r.contains("warnings") && !r["warnings"].empty()) {
    std::cout << "\nWarnings:\n";
    for (const auto& w : r["warnings"]) std::cout << "  - " << w.get<std::string>() << '\n';
  }
  std::cout << "\nNotes:\n";
  for (const auto& n : r["notes"]) std::cout << "  - " << n.get<std::string>() << '\n';
}

int run_identify(const IdentifyOptions& o) {
  const RobotParameters base = base_robot(o);
  const std::string id = o.robot_id.empty() ? api::identified_robot_id(base) : o.robot_id;
  const std::string csv = read_text(o.data_path);
  api::IdentificationOutput out;
  if (o.kind == "geometric") {
    out = api::identify_geometric_csv(csv, base, id);
  } else if (o.kind == "dynamic") {
    if (o.torque_constant.size() != 2) {
      throw ValidationError("--torque-constant", std::to_string(o.torque_constant.size()) + " values",
                            "is required: K1 K2 of eq. 5 in N m/A (reduction x amplifier gain x motor constant)");
    }
    out = api::identify_dynamic_csv(csv, Vec2(o.torque_constant[0], o.torque_constant[1]), o.dynamic, base, id, o.points);
  } else {
    out = api::identify_modal_csv(csv, base, id);
  }
  if (o.json) {
    std::cout << out.result.dump(2) << '\n';
  } else {
    print_summary(out.result);
  }
  if (!o.out_path.empty()) {
    write_text(o.out_path, api::robot_to_json(out.robot).dump(2) + "\n");
    if (!o.json) std::cout << "\nidentified robot \"" << out.robot.id << "\" written to " << o.out_path << '\n';
  }
  return 0;
}

int run_generate(const IdentifyOptions& o) {
  if (o.out_path.empty()) throw ValidationError("--out", "(absent)", "is required: the CSV file to write");
  const RobotParameters base = base_robot(o);
  const std::string seed = std::to_string(o.seed);
  std::string text;
  if (o.generate_kind == "geometric") {
    identification::GeometricGeneratorSettings s;
    s.lengths_m = {base.joints[0].length_m, base.joints[1].length_m};
    s.seed = o.seed;
    text = api::geometric_to_csv(
        identification::generate_geometric(s),
        {"Synthetic laser-tracker data: flextune identify generate geometric --seed " + seed,
         "L1 = " + format_number(s.lengths_m(0)) + " m, L2 = " + format_number(s.lengths_m(1)) + " m (robot " + base.id +
             "), tracker noise " + format_number(s.tracker_noise_m) + " m per coordinate",
         "q1_circle: q1 moving, q2 fixed; q2_circle: q2 moving, q1 fixed; validation: further points"});
  } else if (o.generate_kind == "dynamic") {
    identification::DynamicGeneratorSettings s;
    s.robot = base;
    s.seed = o.seed;
    s.sample_period_s = o.sample_period_s;
    text = api::dynamic_to_csv(
        identification::generate_dynamic(s),
        {"Synthetic encoder and current log: flextune identify generate dynamic --seed " + seed + " --sample-period " +
             format_number(s.sample_period_s),
         "robot " + base.id + " simulated (eq. 3 plant, Jm = 0, dry friction; feedforward + PD at Kp 4441, Kd 184)",
         "torque constants K1 = " + format_number(s.torque_constant_N_m_per_A(0)) + ", K2 = " +
             format_number(s.torque_constant_N_m_per_A(1)) + " N m/A; current noise " +
             format_number(s.current_noise_A) + " A; encoder step " + format_number(s.encoder_resolution_rad) +
             " rad (2^-20 rev)"});
  } else {
    identification::ModalGeneratorSettings s;
    s.robot = base;
    s.seed = o.seed;
    text = api::modal_to_csv(identification::generate_modal(s),
                             {"Synthetic modal data: flextune identify generate modal --seed " + seed,
                              "eq. 4 frequencies of robot " + base.id + " plus " +
                                  format_number(s.frequency_noise_Hz) +
                                  " Hz noise; damping ratios from its joint damping at the first row"});
  }
  write_text(o.out_path, text);
  std::cout << "wrote " << o.out_path << '\n';
  return 0;
}

void add_common(CLI::App* sub, IdentifyOptions& o) {
  sub->add_option("--base", o.base_path,
                  "Robot file giving the parameters the data do not identify (default: presets/robots/scara-s600.json)");
}

}  // namespace

Command add_identify_command(CLI::App& app) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* identify = app.add_subcommand("identify", "Identify the robot model from measurements (docs/identification.md)");
  identify->require_subcommand(1);
  for (const char* kind : {"geometric", "dynamic", "modal"}) {
    const std::string k = kind;
    const char* help = k == "geometric" ? "L1, L2 from laser-tracker points of two circular motions"
                       : k == "dynamic" ? "Inertial constants and friction (eq. 2) from encoder angles and motor currents"
                                        : "Joint stiffness (eq. 4) and damping from natural frequencies and damping ratios";
    CLI::App* sub = identify->add_subcommand(k, help);
    sub->add_option("data", o->data_path, "The measurements (CSV)")->required();
    add_common(sub, *o);
    sub->add_option("--out", o->out_path, "Write the identified robot to this JSON file");
    sub->add_option("--id", o->robot_id, "Id of the identified robot (default: <base id>-identified)");
    sub->add_flag("--json", o->json, "Print the full result as JSON");
    if (k == "dynamic") {
      sub->add_option("--torque-constant", o->torque_constant, "K1 K2 of eq. 5 (N m/A)")->expected(2)->required();
      sub->add_option("--cutoff", o->dynamic.cutoff_Hz, "Butterworth cut-off (Hz)");
      sub->add_option("--order", o->dynamic.filter_order, "Butterworth order (2, 4, 6, 8)");
      sub->add_option("--min-speed", o->dynamic.min_speed_rad_per_s, "Slower samples leave a joint's equation (rad/s)");
      sub->add_option("--points", o->points, "Points per plotted series in --json output");
    }
    sub->callback([o, k] { o->kind = k; });
  }
  CLI::App* generate = identify->add_subcommand("generate", "Write synthetic measurements with stated noise (CSV)");
  generate->add_option("kind", o->generate_kind, "geometric, dynamic or modal")
      ->required()
      ->check(CLI::IsMember({"geometric", "dynamic", "modal"}));
  generate->add_option("--out", o->out_path, "The CSV file to write")->required();
  generate->add_option("--seed", o->seed, "Seed of the noise (std::mt19937_64)");
  generate->add_option("--sample-period", o->sample_period_s, "Dynamic: logging period (s)");
  add_common(generate, *o);
  generate->callback([o] { o->kind = "generate"; });
  return [o] { return o->kind == "generate" ? run_generate(*o) : run_identify(*o); };
}

}  // namespace flextune::cli
