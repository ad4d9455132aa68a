#include "LappingCampaign.hpp"

#include "CampaignScript.hpp"

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace Lapping {

namespace fs = std::filesystem;

namespace {

struct Job {
  std::string dir, command;
};

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string Text(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

bool KeyRun(const std::string& name) {
  return name == "reference" || name == "radius-minus" || name == "radius-plus";
}

// Runs the commands, `jobs` at a time (each through /bin/sh, its output in its log).
void RunAll(const std::vector<Job>& todo, long jobs) {
  std::vector<std::pair<pid_t, const Job*>> running;
  std::size_t next = 0, done = 0;
  std::string failed;
  while (done < todo.size()) {
    while (next < todo.size() && static_cast<long>(running.size()) < jobs && failed.empty()) {
      const Job& job = todo[next++];
      std::cerr << "campaign: start " << job.dir << '\n';
      const pid_t pid = fork();
      if (pid == 0) {
        execl("/bin/sh", "sh", "-c", job.command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      if (pid < 0) throw Util::Error("campaign: cannot start a run (fork failed)");
      running.push_back({pid, &job});
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = wait(&status);
    const auto it = std::find_if(running.begin(), running.end(),
                                 [pid](const auto& r) { return r.first == pid; });
    if (it == running.end()) continue;
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::cerr << "campaign: " << (ok ? "done " : "FAILED ") << it->second->dir << " (" << done
              << "/" << todo.size() << ")\n";
    if (!ok && failed.empty()) failed = it->second->dir;
    running.erase(it);
  }
  if (!failed.empty())
    throw Util::Error("campaign: the run in '" + failed + "' failed", {},
                      "see its log, " + failed + ".log; rerun the campaign to go on (finished "
                      "runs are kept)");
}

} // namespace

const std::vector<CampaignRun>& LappingCampaign::Table48() {
  static const std::vector<CampaignRun> table = {
      {"reference", "référence", 1.6, 15., 10e-6, 1e-3, 7},
      {"pressure-minus", "pression -", 0.8, 15., 10e-6, 1e-3, 7},
      {"pressure-plus", "pression +", 2.4, 15., 10e-6, 1e-3, 7},
      {"speed-minus", "vitesse -", 1.6, 5., 10e-6, 2.5e-3, 7},
      {"speed-plus", "vitesse +", 1.6, 25., 10e-6, 1e-3, 7},
      {"radius-minus", "rayon -", 1.6, 15., 5e-6, 1e-3, 28},
      {"radius-plus", "rayon +", 1.6, 15., 15e-6, 1e-3, 3},
      {"concentration-plus", "concentration +", 1.6, 15., 10e-6, 1e-3, 13},
      {"concentration-plus-plus", "concentration ++", 1.6, 15., 10e-6, 1e-3, 19},
  };
  return table;
}

void LappingCampaign::Execute(const CampaignOptions& o) {
  std::vector<CampaignRun> runs;
  for (const CampaignRun& r : Table48())
    if (o.runs.empty() || std::find(o.runs.begin(), o.runs.end(), r.name) != o.runs.end())
      runs.push_back(r);
  for (const std::string& name : o.runs)
    if (std::none_of(Table48().begin(), Table48().end(),
                     [&](const CampaignRun& r) { return r.name == name; }))
      throw Util::Error("campaign: unknown run '" + name + "'", {},
                        "the runs of Table 4.8: reference, pressure-minus, pressure-plus, "
                        "speed-minus, speed-plus, radius-minus, radius-plus, concentration-plus, "
                        "concentration-plus-plus");
  fs::create_directories(o.out);
  const std::string out = fs::absolute(o.out).string();
  const long seedCount = std::max(o.seeds, o.keySeeds);
  std::vector<Job> blocks, todo;
  for (long seed = 1; seed <= seedCount && o.blockSeeds; ++seed) {
    const std::string path = out + "/blocks/block_seed" + std::to_string(seed) + ".gdd";
    if (fs::exists(path)) continue;
    fs::create_directories(out + "/blocks");
    blocks.push_back({path, Quote(o.program) + " block --size " + Text(o.blockSize) +
                                " --radius " + Text(o.blockRadius) + " --seed " +
                                std::to_string(seed) + " --threads " + std::to_string(o.threads) +
                                " --quiet --out " + Quote(path) + " > " + Quote(path + ".log") +
                                " 2>&1"});
  }
  RunAll(blocks, o.jobs);
  for (const CampaignRun& r : runs)
    for (long seed = 1; seed <= (KeyRun(r.name) ? o.keySeeds : o.seeds); ++seed) {
      const std::string dir = out + "/" + r.name + "/seed" + std::to_string(seed);
      if (fs::exists(dir + "/results.json")) continue;
      const std::string block = o.blockSeeds
                                    ? out + "/blocks/block_seed" + std::to_string(seed) + ".gdd"
                                    : fs::absolute(o.block).string();
      todo.push_back({dir, Quote(o.program) + " run --block " + Quote(block) + " --preload-kg " +
                               Text(r.preloadKg) + " --tool-rpm " + Text(r.rpm) +
                               " --abrasive-radius " + Text(r.abrasiveRadius) + " --abrasives " +
                               std::to_string(r.abrasives) + " --duration " +
                               Text(r.duration * o.durationScale) + " --seed " +
                               std::to_string(seed) + " --threads " + std::to_string(o.threads) +
                               " " + o.extra + " --quiet --out " + Quote(dir) + " > " +
                               Quote(dir + ".log") + " 2>&1"});
      fs::create_directories(fs::path(dir).parent_path());
    }
  RunAll(todo, o.jobs);
  Util::WriteFileAtomically(out + "/campaign_lapping.py", CampaignLappingScript);
  const std::string command = "/usr/bin/python3 " + Quote(out + "/campaign_lapping.py") + " " + Quote(out);
  if (std::system(command.c_str()) != 0)
    throw Util::Error("campaign: the tables could not be written", {},
                      "run " + command + " to see why (Debian's python3 and python3-matplotlib)");
}

} // namespace Lapping
