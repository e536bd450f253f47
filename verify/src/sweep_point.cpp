// One point of a sweep as its own tbeam process, its result written
// atomically; and the local runner that keeps `jobs` points in flight.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "sweep_files.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify {
namespace fs = std::filesystem;
namespace {

std::string stem(const std::string& dir, int index) {
  return fmt::format("{}/points/p{:05d}", dir, index);
}

std::vector<std::string> point_command(const nlohmann::json& m, const nlohmann::json& p,
                                       const std::string& base, const std::string& out) {
  const std::string tbeam = m["tbeam"].get<std::string>();
  if (sweep_what(m) == SweepWhat::fem)
    return {tbeam, "fem", base + ".toml", "--csv", "/dev/null", "--json", out};
  std::vector<std::string> argv = {tbeam, "verify", base + ".toml", "--json", out};
  if (p.contains("fe_results")) {
    argv.push_back("--fe-results");
    argv.push_back(p["fe_results"].get<std::string>());
  }
  return argv;
}

/// The last "tbeam: …" line of the point's log that is not the plan or a
/// warning: the error it ended with (empty for a run that ended well).
std::string last_message(const std::string& log) {
  std::error_code ec;
  if (!fs::is_regular_file(log, ec)) return "";
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("tbeam:", 0) == 0 && line.rfind("tbeam: FE plan:", 0) != 0 &&
        line.rfind("tbeam: warning:", 0) != 0)
      last = line.substr(0, 2000);
  return last;
}

/// The status from how the child ended and what it wrote: a pass (or fail)
/// only with a verify JSON that says so; an exit 0 without one is not a pass.
SweepStatus status_of(const ChildResult& c, const nlohmann::json& out, bool fem_only,
                      std::string& why) {
  if (c.timed_out) return SweepStatus::timed_out;
  if (!c.started || !c.exited) return SweepStatus::crashed;
  const std::string verdict = out.is_object() ? out.value("verdict", "") : "";
  const auto code = exit_code_of(c.exit_code);
  if (!code) return SweepStatus::crashed;
  switch (*code) {
    case ExitCode::ok:
      if (fem_only ? out.is_object() : verdict == "pass")
        return fem_only ? SweepStatus::ok : SweepStatus::pass;
      why = "exit 0 without a result file that says so";
      return SweepStatus::crashed;
    case ExitCode::gate_failed:
      if (verdict == "fail") return SweepStatus::fail;
      why = "exit 1 without a result file that says fail";
      return SweepStatus::crashed;
    case ExitCode::bad_input:
      return SweepStatus::bad_input;
    case ExitCode::cannot_judge:
      return verdict == "cannot_judge" && out.value("error_kind", "") != "numerical_error"
                 ? SweepStatus::cannot_judge
                 : SweepStatus::numerical_error;
    case ExitCode::io_error:
      return SweepStatus::io_error;
    case ExitCode::interrupted:
      break;
  }
  return SweepStatus::crashed;
}

/// The child's own --json output: its JSON, or null when it wrote none or
/// something that is not JSON (the status then says so).
nlohmann::json read_child_json(const std::string& path) {
  constexpr std::size_t kMaxChildJson = std::size_t{16} << 20;  // one verify JSON, ~10 kB
  try {
    const auto text = read_regular_file_if_present(path, kMaxChildJson, "DIR");
    return text ? parse_sweep_json(*text, path) : nlohmann::json();
  } catch (const InputError&) {
    return nullptr;
  }
}

nlohmann::json not_run(const nlohmann::json& p, SweepStatus status, const std::string& message) {
  return {{"index", p["index"]},  {"set", p["set"]},    {"status", to_string(status)},
          {"exit_code", nullptr}, {"message", message}, {"wall_seconds", 0.0}};
}

/// Holds pNNNNN.lock (flock, released when the process ends however it ends).
class PointLock {
 public:
  explicit PointLock(const std::string& path)
      : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    held_ = fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~PointLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  PointLock(const PointLock&) = delete;
  PointLock& operator=(const PointLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_;
  bool held_ = false;
};

void require_same_build(const nlohmann::json& m) {
  const std::string tbeam = m["tbeam"].get<std::string>();
  if (executable_id(tbeam) != m.value("tbeam_id", ""))
    throw InputError("DIR", fmt::format("{} is not the tbeam build that wrote this sweep: its "
                                        "results would be mixed with another build's; write a "
                                        "new sweep",
                                        tbeam));
}

nlohmann::json run_child_point(const std::string& dir, const nlohmann::json& m,
                               const nlohmann::json& p, const SweepRunOptions& opt) {
  const int index = p["index"].get<int>();
  const std::string base = stem(dir, index);
  const std::string out = fmt::format("{}.out.{}.json", base, ::getpid());
  write_output(base + ".toml", [&](std::ostream& o) { o << p["case"].get<std::string>(); });
  ChildOptions o;
  o.log_path = base + ".log";
  o.timeout = m["point_timeout"].get<double>();
  o.stop = opt.stop;
  const std::string stamp = p.contains("fe_results") ? file_stamp(p["fe_results"]) : "";
  const ChildResult c = run_child(point_command(m, p, base, out), o);
  const nlohmann::json result = read_child_json(out);
  fs::remove(out);
  if (c.stopped) return {{"status", to_string(SweepStatus::interrupted)}};
  std::string why;
  const SweepStatus status = status_of(c, result, sweep_what(m) == SweepWhat::fem, why);
  return {{"index", index},
          {"set", p["set"]},
          {"status", to_string(status)},
          {"exit_code", c.exited ? nlohmann::json(c.exit_code) : nlohmann::json(nullptr)},
          {"signal", c.signal},
          {"wall_seconds", c.wall_seconds},
          {"tbeam_id", m.value("tbeam_id", "")},
          {"fe_results_stamp", stamp},
          {"message", c.timed_out ? fmt::format("stopped after --point-timeout {} s", o.timeout)
                      : !c.error.empty() ? c.error
                      : !why.empty()     ? why
                                         : last_message(o.log_path)},
          {"result", result}};
}

}  // namespace

SweepStatus result_status(const nlohmann::json& result) {
  // Every result here was written by run_sweep_point or read back checked
  // (read_point_result): its status is one of the names.
  return parse_sweep_status(result.at("status").get<std::string>()).value();
}

std::string executable_id(const std::string& path) {
  // A regular file only (the manifest's "tbeam" may name /dev/zero or a FIFO).
  InputFile file(path, "tbeam", true);
  return content_id(file.stream());
}

bool point_finished(const std::string& dir, const nlohmann::json& m, int index, bool retry) {
  std::string why;
  const auto found =
      read_point_result(stem(dir, index) + ".json", m, static_cast<std::size_t>(index), why);
  if (!found) return false;  // none, or not one of this point's: run the point (again)
  return !(retry && retried(result_status(*found)));
}

nlohmann::json run_sweep_point(const std::string& dir, const nlohmann::json& m, int index,
                               const SweepRunOptions& opt) {
  if (index < 0 || static_cast<std::size_t>(index) >= m["points"].size())
    throw InputError(
        "N", fmt::format("point {} is not in the sweep (0 … {})", index, m["points"].size() - 1));
  const auto& p = m["points"][static_cast<std::size_t>(index)];
  const std::string base = stem(dir, index);
  for (const char* ext : {".json", ".toml", ".log", ".lock"}) require_own_file(base + ext);
  const PointLock lock(base + ".lock");
  if (!lock.held()) return {{"status", to_string(SweepStatus::busy)}};
  if (point_finished(dir, m, index, opt.retry)) {
    std::string why;  // read again: the file may have gone since (then the point runs)
    if (const auto done =
            read_point_result(base + ".json", m, static_cast<std::size_t>(index), why))
      return *done;
  }
  nlohmann::json r;
  if (p.contains("refused")) {
    r = not_run(p, SweepStatus::bad_input, p["refused"]["message"].get<std::string>());
  } else if (p.value("over_budget", false)) {
    r = not_run(
        p, SweepStatus::over_budget,
        fmt::format("predicted {:.0f} s, over --budget {} s",
                    p["planned"]["predicted_seconds"].get<double>(), m["budget"].get<double>()));
  } else {
    require_same_build(m);
    r = run_child_point(dir, m, p, opt);
    if (r.size() == 1) return r;  // interrupted: nothing recorded
  }
  if (p.contains("planned")) r["planned"] = p["planned"];
  if (p.contains("case")) r["case_id"] = case_id(p["case"].get<std::string>());
  write_output(base + ".json", [&](std::ostream& o) { o << dump_exact(r, 1); });
  return r;
}

int run_sweep_local(const std::string& dir, const SweepRunOptions& opt) {
  const nlohmann::json m = read_manifest(dir);
  std::vector<int> todo;
  for (const auto& p : m["points"])
    if (!point_finished(dir, m, p["index"].get<int>(), opt.retry))
      todo.push_back(p["index"].get<int>());
  std::mutex mu;
  std::size_t next = 0;
  int ran = 0;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      int index;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (next >= todo.size() || (opt.stop && opt.stop->load()) || error) return;
        index = todo[next++];
      }
      try {
        const auto r = run_sweep_point(dir, m, index, opt);
        std::lock_guard<std::mutex> lock(mu);
        const SweepStatus status = result_status(r);
        if (status == SweepStatus::interrupted) continue;
        ran += status != SweepStatus::busy;
        if (opt.progress)
          fmt::print(
              stderr, "tbeam sweep: point {} {} ({:.1f} s) — {}/{} done this run\n", index,
              status == SweepStatus::busy ? "is being run by another process" : to_string(status),
              r.value("wall_seconds", 0.0), ran, todo.size());
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::max(1, opt.jobs); ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return ran;
}

}  // namespace tbeam::verify
