// glint validate: checks scenario files without running them.
#include <iostream>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "dynamics/util/json_parse.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "server/scenario/scenario.hpp"
#include "server/scenario/scenario_check.hpp"
#include "server/survey/survey_spec.hpp"
#include "server/scenario/work_budget.hpp"

namespace glint::cli {
namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  std::string format = "text";
  bool force = false;
};

nlohmann::json summary(const server::Scenario& s, const std::string& path, const server::WorkEstimate& w) {
  nlohmann::json j;
  j["file"] = path;
  j["valid"] = true;
  j["name"] = s.name;
  j["model"] = s.object.model;
  j["epochs"] = s.time.offsets_s.size();
  j["start_utc"] = format_iso8601_utc(s.time.start);
  j["end_utc"] = format_iso8601_utc(s.time.start + s.time.offsets_s.back());
  j["attitude"] = std::string(to_string(s.attitude.model));
  j["bands"] = s.render.bands;
  j["work"] = {{"epochs", w.epochs},       {"exposure_samples", w.exposure_samples}, {"pixels", w.pixels},
               {"samples_per_pixel", w.samples_per_pixel}, {"path_samples", w.path_samples}};
  return j;
}

// A survey file (glint.survey/1) is recognised by its schema; unreadable JSON goes the scenario way.
// The strict parser with its size and depth limits; a file it refuses is reported by the
// scenario path that follows.
bool is_survey_file(const std::string& path) {
  try {
    return server::is_survey_document(parse_json_file(path, "scenario or survey file"));
  } catch (const InputError&) {
    return false;
  }
}

// Every curve's scenario is parsed; the references (model, site, materials) of the first are checked.
nlohmann::json validate_survey(const std::string& path, const std::string& assets) {
  const server::SurveySpec spec = server::load_survey_file(path);
  for (std::size_t i = 0; i < spec.curve_count(); ++i) {
    try {
      server::Scenario s = server::parse_scenario(server::survey_curve(spec, i).scenario);
      if (i == 0) server::check_scenario_references(s, assets);
    } catch (const InputError& e) {
      throw InputError(e.code(), "curve " + std::to_string(i) + " " + e.where(), e.message() + " (after applying the variations)");
    }
  }
  return {{"file", path}, {"valid", true}, {"kind", "survey"}, {"name", spec.name}, {"curves", spec.curve_count()}};
}

}  // namespace

Command add_validate_command(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand("validate", "Check scenario files (schema, ranges, references) without running them");
  sub->add_option("scenarios", args->files, "Scenario JSON files")->required()->check(CLI::ExistingFile);
  sub->add_option("--format", args->format, "Report format")->check(CLI::IsMember({"text", "json"}))->capture_default_str();
  sub->add_flag("--force", args->force, "Accept work beyond the compute budget (docs/limits.md)");
  auto run = [args, &global]() {
    std::size_t bad = 0;
    nlohmann::json report = nlohmann::json::array();
    for (const auto& f : args->files) {
      try {
        if (is_survey_file(f)) {
          report.push_back(validate_survey(f, assets_dir(global)));
          if (args->format == "text")
            std::cout << "ok: " << f << ": survey, " << report.back()["curves"].get<std::size_t>() << " curves\n";
          continue;
        }
        server::Scenario s = server::load_scenario_file(f);
        server::check_scenario_references(s, assets_dir(global));
        const server::WorkEstimate work = server::estimate_work(s);
        if (!args->force) server::check_work_budget(work);
        report.push_back(summary(s, f, work));
        if (args->format == "text")
          std::cout << "ok: " << f << ": " << s.time.offsets_s.size() << " epochs from " << format_iso8601_utc(s.time.start)
                    << ", model " << s.object.model << ", attitude " << to_string(s.attitude.model) << "; work " << server::describe(work)
                    << "\n";
      } catch (const InputError& e) {
        ++bad;
        report.push_back({{"file", f}, {"valid", false}, {"code", std::string(e.code_name())}, {"pointer", e.where()}, {"message", e.message()}});
        // Errors located in the file itself (JSON syntax) already start with its path.
        const std::string what = printable(e.what());
        if (args->format == "text")
          std::cerr << "glint: error: " << (what.rfind(f, 0) == 0 ? what : f + ": " + what) << "\n";
      }
    }
    if (args->format == "json") std::cout << report.dump(2) << "\n";
    if (bad) throw InputError(ErrorCode::invalid_scenario, "", std::to_string(bad) + " of " + std::to_string(args->files.size()) + " scenario(s) are invalid");
  };
  return {sub, run};
}

}  // namespace glint::cli
