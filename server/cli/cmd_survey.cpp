// glint survey: run an ensemble of light curves described by a glint.survey/1 file, analyse
// each, and summarise (survey.csv, histograms, survey.json); resumable, shardable.
// glint survey merge: join shard folders into the result of an unsharded run.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "dynamics/core/error.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "server/survey/run_survey.hpp"
#include "server/survey/survey_spec.hpp"

namespace glint::cli {
namespace {

std::atomic<bool> g_cancel{false};
// During a survey a signal cancels cleanly (finished curves kept for --resume) instead of the
// process-wide cleanup-and-exit handler (dynamics/util/temp_files.hpp), which is restored after.
void on_survey_signal(int) { g_cancel.store(true); }

struct SurveyArgs {
  std::string survey, out, keep = "spectra", shard = "0/1";
  bool resume = false;
  int threads = 0;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

void parse_shard(const std::string& text, std::size_t& i, std::size_t& n) {
  unsigned long a = 0, b = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lu/%lu%c", &a, &b, &tail) != 2 || b < 1 || a >= b)
    throw InputError(ErrorCode::invalid_value, "--shard", "expected i/N with 0 <= i < N (e.g. 3/8), got \"" + text + "\"");
  i = a;
  n = b;
}

}  // namespace

Command add_survey_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<SurveyArgs>();
  CLI::App* sub = app.add_subcommand("survey", "Run a survey of light curves (glint.survey/1) and histogram their frequencies");
  sub->add_option("survey", o->survey, "Survey JSON file");
  sub->add_option("--out,-o", o->out, "Output folder");
  sub->add_flag("--resume", o->resume, "Continue an interrupted survey in --out without redoing finished curves");
  sub->add_option("--keep", o->keep, "Per curve: the light curve and its spectrum, or the spectrum only")
      ->check(CLI::IsMember({"curves", "spectra"}))->capture_default_str();
  sub->add_option("--shard", o->shard, "Run the i-th of N deterministic slices (0-based), e.g. 3/8")->capture_default_str();
  sub->add_option("--threads", o->threads, "Curve workers (0 = all cores)")->check(CLI::NonNegativeNumber);
  CLI::App* merge = sub->add_subcommand("merge", "Merge shard folders into the result of an unsharded run");
  merge->add_option("dirs", o->merge_dirs, "Shard output folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out,-o", o->merge_out, "Merged output folder (may be one of the shard folders)")->required();
  auto run = [o, merge, &global]() {
    if (merge->parsed()) {
      server::merge_survey(o->merge_dirs, o->merge_out);
      if (!global.quiet) std::fprintf(stderr, "merged %zu folder(s) into %s\n", o->merge_dirs.size(), o->merge_out.c_str());
      return;
    }
    if (o->survey.empty()) throw InputError(ErrorCode::missing_field, "survey", "a survey file is required (or `glint survey merge`)");
    if (o->out.empty()) throw InputError(ErrorCode::missing_field, "--out", "an output folder is required");
    server::SurveyRunOptions ro;
    parse_shard(o->shard, ro.shard_index, ro.shard_count);
    const server::SurveySpec spec = server::load_survey_file(o->survey);
    ro.out_dir = o->out;
    ro.assets_dir = assets_dir(global);
    ro.threads = o->threads;
    ro.keep = o->keep;
    ro.resume = o->resume;
    ro.progress = global.quiet ? Progress::Mode::quiet : Progress::Mode::automatic;
    ro.cancel = &g_cancel;
    g_cancel = false;
    auto old_int = std::signal(SIGINT, on_survey_signal);
    auto old_term = std::signal(SIGTERM, on_survey_signal);
    server::SurveyRunReport rep;
    try {
      rep = server::run_survey(spec, ro);
    } catch (...) {
      std::signal(SIGINT, old_int);
      std::signal(SIGTERM, old_term);
      throw;
    }
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    if (!global.quiet)
      std::fprintf(stderr,
                   "survey: %zu curves in this shard, %zu resumed, %zu computed; %.1f s wall "
                   "(summed over workers: setup %.1f s, render %.1f s, analysis %.2f s, I/O %.2f s)\n",
                   rep.curves, rep.resumed, rep.computed, rep.wall_s, rep.setup_s, rep.render_s, rep.analysis_s, rep.io_s);
    if (rep.cancelled) {
      std::fprintf(stderr, "glint: survey interrupted; finished curves are kept — continue with --resume\n");
      std::fflush(stderr);
      std::exit(130);
    }
  };
  return {sub, run};
}

}  // namespace glint::cli
