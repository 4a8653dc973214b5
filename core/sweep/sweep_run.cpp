// SPDX-License-Identifier: MIT
#include "core/sweep/sweep_run.hpp"
#include "core/sweep/sweep_process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/integrate/run.hpp"
#include "core/io/io_error.hpp"
#include "core/scene/build.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/input_error.hpp"
#include "core/util/provenance.hpp"

namespace demcheck {
namespace {

std::atomic<int> g_stop{0};
extern "C" void on_stop(int sig) { g_stop.store(sig); }

nlohmann::json read_done(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;  // a torn or foreign file: the member is simply not done
  }
}

void fill_from_done(MemberRun& m, const nlohmann::json& d) {
  m.steps = d.value("steps", std::int64_t(0));
  m.particles = d.value("particles", std::size_t(0));
  m.wall_seconds = d.value("wall_seconds", 0.0);
  m.particle_steps_per_second = d.value("particle_steps_per_second", 0.0);
  m.dt_over_tc = d.value("dt_over_tc", 0.0);
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "no output" : last;
}

// The forked child: run the member, its stdout and stderr into run.log. Returns the exit code.
int run_member_process(const MemberRun& m) {
  const int fd = ::open(m.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
  }
  try {
    Scene sc = load_scene_file(m.scene_file);
    sc.output_contacts = true;  // the sweep's analysis needs the contact stress
    RunOptions ro;
    ro.output_file = m.trajectory;
    ro.progress = false;
    ro.log = &std::cout;
    const RunResult r = run_scene(sc, ro);
    std::cout << fmt::format("{} steps of {} particles in {:.3f} s: {:.4g} particle-steps/s\n", r.steps, r.particles,
                             r.wall_seconds, r.particle_steps_per_second);
    if (r.interrupted) {
      std::cout << "interrupted at step " << r.steps << "\n";
      return 130;
    }
    nlohmann::json d = {{"member", m.name},
                        {"provenance_hash", m.provenance_hash},
                        {"provenance", provenance()},
                        {"steps", r.steps},
                        {"particles", r.particles},
                        {"frames", r.frames},
                        {"wall_seconds", r.wall_seconds},
                        {"particle_steps_per_second", r.particle_steps_per_second},
                        {"dt_over_tc", r.timestep.dt_over_tc()}};
    write_file_atomically(m.dir + "/done.json", d.dump(2) + "\n");
    return 0;
  } catch (const StabilityError& e) {
    std::cout << "demcheck: run stopped: " << e.what() << "\n";
    return 1;
  } catch (const InputError& e) {
    std::cout << "demcheck: " << e.what() << "\n";
    return 2;
  } catch (const SceneError& e) {
    std::cout << "demcheck: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout << "demcheck: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

std::string member_provenance_hash(const std::string& scene_text) {
  std::string s = scene_text;
  for (const auto& [k, v] : provenance())
    if (k != "host" && k != "threads") s += "\n" + k + "=" + v;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

namespace sweep_detail {

StopGuard::StopGuard() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns on a signal
  g_stop.store(0);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}
StopGuard::~StopGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}
bool StopGuard::requested() const { return g_stop.load() != 0; }

std::deque<std::size_t> prepare_members(const SweepSpec& spec, const SweepRunOptions& opt, std::vector<MemberRun>& runs,
                                        bool touch_files) {
  const auto log = [&](const std::string& line) {
    if (opt.log) opt.log(line);
  };
  // 1. Every member's scene, checked before anything runs: a typo in member 7 must not cost the
  //    first six runs.
  runs.clear();
  std::vector<std::string> texts;
  for (const SweepMember& m : spec.members) {
    MemberRun r;
    r.name = m.name;
    r.dir = opt.out_dir + "/members/" + m.name;
    r.scene_file = r.dir + "/scene.yaml";
    r.trajectory = r.dir + "/trajectory.h5";
    r.log_file = r.dir + "/run.log";
    const std::string text = member_scene_text(spec, m);
    try {
      const Scene sc = load_scene_text(text, r.scene_file);
      (void)build_system(sc);
    } catch (const InputError& e) {
      throw InputError(spec.source, 0, 0, "", "member " + m.name + ": " + e.what());
    } catch (const SceneError& e) {
      throw InputError(spec.source, 0, 0, "", "member " + m.name + ": " + e.what());
    }
    r.provenance_hash = member_provenance_hash(text);
    texts.push_back(text);
    runs.push_back(r);
  }
  std::deque<std::size_t> queue;
  if (!touch_files) return queue;
  // 2. Folders, scenes, and which members are done already.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    MemberRun& r = runs[i];
    std::filesystem::create_directories(r.dir);
    write_file_atomically(r.scene_file, texts[i]);
    const nlohmann::json done = read_done(r.dir + "/done.json");
    const bool same = done.is_object() && done.value("provenance_hash", "") == r.provenance_hash &&
                      std::filesystem::exists(r.trajectory);
    if (same && !opt.force) {
      r.status = MemberRun::Status::Skipped;
      fill_from_done(r, done);
      log(fmt::format("{}: done before with the same provenance ({}): skipped", r.name, r.provenance_hash));
      continue;
    }
    if (done.is_object() && !same)
      log(fmt::format("{}: its scene or the build changed since its last run: running it again", r.name));
    std::filesystem::remove(r.dir + "/done.json");
    queue.push_back(i);
  }
  return queue;
}

pid_t launch_member(const MemberRun& m) {
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("sweep: fork failed");
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const int rc = run_member_process(m);
    std::cout.flush();
    std::fflush(nullptr);
    ::_exit(rc);
  }
  return pid;
}

void finish_member(MemberRun& r, int rc, std::size_t finished, std::size_t to_run,
                   const std::function<void(const std::string&)>& log_fn) {
  const auto log = [&](const std::string& line) {
    if (log_fn) log_fn(line);
  };
  if (rc == 0) {
    r.status = MemberRun::Status::Done;
    fill_from_done(r, read_done(r.dir + "/done.json"));
    log(fmt::format("[{}/{}] {}: {} steps of {} particles in {:.1f} s ({:.3g} particle-steps/s)", finished, to_run,
                    r.name, r.steps, r.particles, r.wall_seconds, r.particle_steps_per_second));
  } else if (rc == 130 || rc == 128 + SIGINT || rc == 128 + SIGTERM) {
    r.status = MemberRun::Status::Interrupted;
    r.message = "interrupted: " + last_line(r.log_file);
    log(fmt::format("[{}/{}] {}: interrupted", finished, to_run, r.name));
  } else {
    r.status = MemberRun::Status::Failed;
    r.message = last_line(r.log_file);
    log(fmt::format("[{}/{}] {}: FAILED (exit {}): {} (log: {})", finished, to_run, r.name, rc, r.message, r.log_file));
  }
}

int exit_code(int wait_status) {
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + (WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0);
}

}  // namespace sweep_detail

std::vector<MemberRun> run_sweep(const SweepSpec& spec, const SweepRunOptions& opt) {
  using namespace sweep_detail;
  const auto log = [&](const std::string& line) {
    if (opt.log) opt.log(line);
  };
  std::vector<MemberRun> runs;
  std::deque<std::size_t> queue = prepare_members(spec, opt, runs, true);
  // 3. The pool.
  int jobs = opt.jobs > 0 ? opt.jobs : spec.jobs > 0 ? spec.jobs : int(std::thread::hardware_concurrency());
  jobs = std::max(1, jobs);
  const std::size_t to_run = queue.size();
  if (to_run > 0) log(fmt::format("running {} of {} members, {} at a time", to_run, runs.size(), jobs));
  const StopGuard stop;
  std::map<pid_t, std::size_t> running;
  std::size_t finished = 0;
  bool forwarded = false;
  while (!queue.empty() || !running.empty()) {
    while (!stop.requested() && !queue.empty() && int(running.size()) < jobs) {
      const std::size_t i = queue.front();
      queue.pop_front();
      const pid_t pid = launch_member(runs[i]);
      running[pid] = i;
      log(fmt::format("{}: started (log: {})", runs[i].name, runs[i].log_file));
    }
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid < 0) {
      if (errno != EINTR) break;
      if (stop.requested() && !forwarded) {
        // A terminal's Ctrl-C reaches the children itself; a SIGTERM to this process alone must be
        // passed on, so that every member closes its files.
        for (const auto& [p, i] : running) ::kill(p, SIGTERM);
        forwarded = true;
        log("stopping: no new member starts; the running ones finish their frame");
      }
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    MemberRun& r = runs[it->second];
    running.erase(it);
    ++finished;
    finish_member(r, exit_code(st), finished, to_run, opt.log);
  }
  for (std::size_t i : queue) {
    runs[i].status = MemberRun::Status::Interrupted;
    runs[i].message = "not started: the sweep was interrupted";
  }
  return runs;
}

}  // namespace demcheck
