// `monotower campaign FILE [-j N] [-o FILE.h5] [--csv] [--shard K/N]` and
// `monotower campaign merge SHARD... [-o FILE.h5] [--csv]`: uncertainty and parameter studies
// (README, "Campaigns"). Under `mpirun -np R` the ranks share the samples and rank 0 writes.
#include <fmt/core.h>

#include <cstdlib>
#include <memory>

#include "campaign/CampaignFile.hpp"
#include "campaign/CampaignRunner.hpp"
#include "cli/Commands.hpp"
#include "cli/ModelOptions.hpp"
#include "core/Errors.hpp"
#include "scenario/Scenario.hpp"

namespace monotower {
namespace {

struct CampaignArgs {
  std::string file, output, shard;
  int threads = 1;
  std::int64_t stop_after = 0;
  bool csv = false, quiet = false;
  std::vector<std::string> shards;  // merge
  std::string merge_output;
  bool merge_csv = false;
  CLI::App* merge = nullptr;
  HydroSource hydro;
};

// "K/N", else K from SLURM_ARRAY_TASK_ID and N from SLURM_ARRAY_TASK_COUNT when only one or neither is given.
void parse_shard(const std::string& text, int& k, int& n) {
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  std::string ks = text, ns;
  const auto slash = text.find('/');
  if (slash != std::string::npos) ks = text.substr(0, slash), ns = text.substr(slash + 1);
  if (ks.empty() && task) ks = task;
  if (ns.empty() && count) ns = count;
  const std::string rule =
      "give --shard K/N with 0 <= K < N (K defaults to SLURM_ARRAY_TASK_ID, N to SLURM_ARRAY_TASK_COUNT)";
  auto to_int = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--shard", "K/N", text.empty() ? "(empty)" : text, rule);
    return std::stoi(s);
  };
  k = to_int(ks);
  n = to_int(ns);
  if (!(n >= 1 && k < n)) throw InputError("--shard", "K/N", fmt::format("{}/{}", k, n), rule);
}

int run(const CampaignArgs& a) {
  if (a.merge && a.merge->parsed()) return campaign::merge_campaign(a.shards, a.merge_output, a.merge_csv);
  if (a.file.empty())
    throw InputError("campaign", "FILE", "(missing)",
                     "give a campaign file, e.g. scenarios/campaigns/draugen-uncertainty.toml");
  const campaign::Campaign c = campaign::load_campaign(a.file);
  // The target's own values against their usual ranges, once before the samples (a sample's values are
  // the study's choice; a failed sample's reason names those outside their range).
  print_warnings(c.target == campaign::Target::Model ? load_model_text(c.target_text, c.target_path)
                                                     : load_scenario(c.target_path).model);
  campaign::RunOptions o;
  o.threads = a.threads;
  o.output = a.output;
  o.csv = a.csv;
  o.progress = !a.quiet;
  o.stop_after = a.stop_after;
  o.hydro = std::make_shared<HydroDatabases>(a.hydro);
  if (!a.shard.empty()) parse_shard(a.shard, o.shard, o.shards);
  const int rc = campaign::run_campaign(c, o);
  o.hydro->store_all();
  return rc;
}

}  // namespace

void register_campaign(CLI::App& app, std::vector<CommandRunner>& runners) {
  auto a = std::make_shared<CampaignArgs>();
  CLI::App* cmd = app.add_subcommand("campaign", "uncertainty / parameter study over many samples (HDF5)");
  cmd->add_option("file", a->file, "campaign file (TOML), e.g. scenarios/campaigns/draugen-uncertainty.toml");
  cmd->add_option("-j,--jobs", a->threads, "worker threads per process")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("-o,--output", a->output, "campaign HDF5 file (default output/<name>.h5)");
  cmd->add_flag("--csv", a->csv, "also write inputs and outputs as CSV beside the HDF5 file");
  cmd->add_option("--shard", a->shard,
                  "K/N: run samples i with i mod N = K into a shard file (Slurm job arrays; K, N default to "
                  "SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  ModelOptions::add_hydro_options(cmd, a->hydro);
  cmd->add_option("--stop-after", a->stop_after,
                  "stop after N new samples, leaving the journal as a killed run would (a later run resumes)")
      ->check(CLI::Range(std::int64_t(1), std::int64_t(1) << 40));
  a->merge = cmd->add_subcommand("merge", "combine shard files into the campaign file a single run writes");
  a->merge->add_option("shards", a->shards, "shard files (*.shard-K-of-N.journal)")->required();
  a->merge->add_option("-o,--output", a->merge_output, "campaign HDF5 file (default output/<name>.h5)");
  a->merge->add_flag("--csv", a->merge_csv, "also write the CSV");
  runners.push_back({cmd, [a] { return run(*a); }});
}

}  // namespace monotower
