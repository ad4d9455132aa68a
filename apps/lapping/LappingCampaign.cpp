#include "LappingCampaign.hpp"

#include "CampaignScript.hpp"

#include "GranOO/Cluster/Ranks.hpp"
#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StopSignals.hpp"

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <sstream>
#include <thread>
#include <utility>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace Lapping {

namespace fs = std::filesystem;

namespace {

struct Job {
  std::string dir, command;
  bool restart = false; // continues from dir/checkpoint.gdd
};

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string Text(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

std::string Checkpoints(std::int64_t every, bool restart) {
  if (every == 0) return {};
  return " --checkpoint-every " + std::to_string(every) + (restart ? " --restart" : "");
}

bool KeyRun(const std::string& name) {
  return name == "reference" || name == "radius-minus" || name == "radius-plus";
}

// Runs the commands, `jobs` at a time (each through /bin/sh, its output in its log). SIGINT or
// SIGTERM stops the starts and is passed on to the running commands (a run writes its
// checkpoint and stops, docs/checkpoint.md); returns that signal, or 0 when all ended.
int RunAll(const std::vector<Job>& todo, long jobs, const std::string& label) {
  const Util::StopSignals signals;
  std::vector<std::pair<pid_t, const Job*>> running;
  std::size_t next = 0, done = 0;
  std::string failed;
  int forwarded = 0;
  while (done < todo.size()) {
    const int stop = Util::StopSignals::Requested();
    while (next < todo.size() && static_cast<long>(running.size()) < jobs && failed.empty() &&
           stop == 0) {
      const Job& job = todo[next++];
      // One write per line: the ranks of an mpirun launch share the terminal.
      std::cerr << label + (job.restart ? "continue " : "start ") + job.dir +
                       (job.restart ? " from its checkpoint\n" : "\n");
      const pid_t pid = fork();
      if (pid == 0) {
        execl("/bin/sh", "sh", "-c", job.command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      if (pid < 0) throw Util::Error("campaign: cannot start a run (fork failed)");
      running.push_back({pid, &job});
    }
    if (running.empty()) break;
    if (stop != 0 && forwarded == 0) {
      for (const auto& r : running) kill(r.first, stop);
      forwarded = stop;
    }
    // Polled, so that a signal arriving now is passed on within the pause.
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid < 0 && errno != EINTR)
      throw Util::Error(std::string("campaign: waiting for the runs failed: ") +
                        std::strerror(errno));
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = std::find_if(running.begin(), running.end(),
                                 [pid](const auto& r) { return r.first == pid; });
    if (it == running.end()) continue;
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const bool stopped = forwarded != 0 && !ok;
    std::cerr << label + (ok ? "done " : stopped ? "stopped " : "FAILED ") + it->second->dir +
                     " (" + std::to_string(done) + "/" + std::to_string(todo.size()) + ")\n";
    if (!ok && !stopped && failed.empty()) failed = it->second->dir;
    running.erase(it);
  }
  if (!failed.empty())
    throw Util::Error("campaign: the run in '" + failed + "' failed", {},
                      "see its log, " + failed + ".log; rerun the campaign to go on (finished "
                      "runs are kept, stopped ones continue from DIR/checkpoint.gdd: remove it "
                      "to start a run afresh)");
  return std::max(forwarded, Util::StopSignals::Requested());
}

// The blocks of --block-seeds still to cook.
std::vector<Job> BlockJobs(const CampaignOptions& o, const std::string& out) {
  std::vector<Job> blocks;
  for (long seed = 1; seed <= std::max(o.seeds, o.keySeeds) && o.blockSeeds; ++seed) {
    const std::string path = out + "/blocks/block_seed" + std::to_string(seed) + ".gdd";
    if (fs::exists(path)) continue;
    fs::create_directories(out + "/blocks");
    blocks.push_back({path, "exec " + Quote(o.program) + " block --size " + Text(o.blockSize) +
                                " --radius " + Text(o.blockRadius) + " --seed " +
                                std::to_string(seed) + " --threads " + std::to_string(o.threads) +
                                " --quiet --out " + Quote(path) + " > " + Quote(path + ".log") +
                                " 2>&1"});
  }
  return blocks;
}

// The (run, seed) pairs without results, a stopped one continuing from its checkpoint.
std::vector<Job> RunJobs(const CampaignOptions& o, const std::vector<CampaignRun>& runs,
                         const std::string& out) {
  std::vector<Job> todo;
  for (const CampaignRun& r : runs)
    for (long seed = 1; seed <= (KeyRun(r.name) ? o.keySeeds : o.seeds); ++seed) {
      const std::string dir = out + "/" + r.name + "/seed" + std::to_string(seed);
      if (fs::exists(dir + "/results.json")) {
        fs::remove(dir + "/checkpoint.gdd"); // left if it finished as its campaign stopped
        continue;
      }
      const std::string block = o.blockSeeds
                                    ? out + "/blocks/block_seed" + std::to_string(seed) + ".gdd"
                                    : fs::absolute(o.block).string();
      // exec: the signals passed on reach the run itself, not a shell.
      const bool restart = o.checkpointEvery > 0 && fs::exists(dir + "/checkpoint.gdd");
      todo.push_back({dir,
                      "exec " + Quote(o.program) + " run --block " + Quote(block) +
                          " --preload-kg " + Text(r.preloadKg) + " --tool-rpm " + Text(r.rpm) +
                          " --abrasive-radius " + Text(r.abrasiveRadius) + " --abrasives " +
                          std::to_string(r.abrasives) + " --duration " +
                          Text(r.duration * o.durationScale) + " --seed " +
                          std::to_string(seed) + " --threads " + std::to_string(o.threads) +
                          " " + o.extra + Checkpoints(o.checkpointEvery, restart) +
                          " --quiet --out " + Quote(dir) + (restart ? " >> " : " > ") +
                          Quote(dir + ".log") + " 2>&1",
                      restart});
    }
  return todo;
}

std::string ReadIfExists(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The files of a finished run that the campaign's tables read.
const char* const TableInputs[] = {"results.json", "Damage.txt"};

// The root's list of jobs, on every rank.
std::vector<Job> SharedList(const std::vector<Job>& rootList, const Cluster::Ranks& ranks) {
  std::vector<std::string> fields;
  for (const Job& job : rootList)
    fields.insert(fields.end(), {job.dir, job.command, job.restart ? "1" : "0"});
  fields = Cluster::Ranks::Unpack(ranks.Share(Cluster::Ranks::Pack(fields)));
  std::vector<Job> list;
  for (std::size_t k = 0; k + 2 < fields.size(); k += 3)
    list.push_back({fields[k], fields[k + 1], fields[k + 2] == "1"});
  return list;
}

// The ranks' outcomes meet: every rank's stop signal and first failure (returned: the largest
// signal, the first failure's text), and the table inputs of its finished runs, which the root
// writes where it does not see them (a root that shares no file system with the others:
// docs/scaling.md).
std::pair<int, std::string> MeetOutcomes(const std::vector<Job>& mine, int signal,
                                         const std::string& failure,
                                         const Cluster::Ranks& ranks) {
  std::vector<std::string> outcome = {std::to_string(signal), failure};
  for (const Job& job : mine)
    if (fs::exists(job.dir + "/results.json"))
      for (const char* name : TableInputs)
        outcome.insert(outcome.end(), {job.dir + "/" + name, ReadIfExists(job.dir + "/" + name)});
  std::string first;
  for (const std::string& message : ranks.Exchange(Cluster::Ranks::Pack(outcome))) {
    const std::vector<std::string> from = Cluster::Ranks::Unpack(message);
    signal = std::max(signal, std::stoi(from.at(0)));
    if (first.empty()) first = from.at(1);
    for (std::size_t k = 2; ranks.Root() && k + 1 < from.size(); k += 2)
      if (!fs::exists(from[k])) {
        fs::create_directories(fs::path(from[k]).parent_path());
        Util::WriteFileAtomically(from[k], from[k + 1]);
      }
  }
  return {signal, first};
}

// The jobs that the root listed: each rank runs its share (job k is rank k mod N's) `jobs` at
// a time, then the ranks' outcomes meet. Returns the largest stop signal of any rank;
// rethrows the first failure of any rank.
int RunShared(const std::vector<Job>& rootList, long jobs, const Cluster::Ranks& ranks) {
  const std::vector<Job> list = SharedList(rootList, ranks);
  std::vector<Job> mine;
  for (std::size_t k = 0; k < list.size(); ++k)
    if (ranks.Mine(k)) mine.push_back(list[k]);
  for (const Job& job : mine) fs::create_directories(fs::path(job.dir).parent_path());
  const std::string label = ranks.Size() > 1
                                ? "campaign (rank " + std::to_string(ranks.Rank()) + "): "
                                : "campaign: ";
  int signal = 0;
  std::exception_ptr failure;
  std::string failureText;
  try {
    signal = RunAll(mine, jobs, label);
  } catch (const std::exception& e) {
    if (ranks.Size() == 1) throw;
    failure = std::current_exception(), failureText = e.what();
  }
  if (signal == 0 && !failure) // all finished: their checkpoints are not needed
    for (const Job& job : mine) {
      std::error_code none; // a block's job has no directory
      fs::remove(job.dir + "/checkpoint.gdd", none);
    }
  if (ranks.Size() == 1) return signal;
  const auto [any, firstFailure] = MeetOutcomes(mine, signal, failureText, ranks);
  if (failure) std::rethrow_exception(failure);
  if (!firstFailure.empty()) throw Util::Error(firstFailure);
  return any;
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

int LappingCampaign::Execute(const CampaignOptions& o, const Cluster::Ranks& ranks) {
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
  if (ranks.Root()) fs::create_directories(o.out);
  const std::string out = fs::absolute(o.out).string();
  if (const int signal = RunShared(ranks.Root() ? BlockJobs(o, out) : std::vector<Job>(),
                                   o.jobs, ranks))
    return signal;
  if (const int signal = RunShared(ranks.Root() ? RunJobs(o, runs, out) : std::vector<Job>(),
                                   o.jobs, ranks))
    return signal;
  if (!ranks.Root()) return 0;
  Util::WriteFileAtomically(out + "/campaign_lapping.py", CampaignLappingScript);
  const std::string command =
      "/usr/bin/python3 " + Quote(out + "/campaign_lapping.py") + " " + Quote(out);
  if (std::system(command.c_str()) != 0)
    throw Util::Error("campaign: the tables could not be written", {},
                      "run " + command + " to see why (Debian's python3 and python3-matplotlib)");
  return 0;
}

} // namespace Lapping
