// One point of a sweep as its own tbeam process, its result written
// atomically; and the local runner that keeps `jobs` points in flight.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "tbeam/core/error.hpp"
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
                                       const std::string& base) {
  const std::string tbeam = m["tbeam"].get<std::string>();
  if (m["what"] == "fem")
    return {tbeam, "fem", base + ".toml", "--csv", "/dev/null", "--json", base + ".out.json"};
  std::vector<std::string> argv = {tbeam, "verify", base + ".toml", "--json", base + ".out.json"};
  if (p.contains("fe_results")) {
    argv.push_back("--fe-results");
    argv.push_back(p["fe_results"].get<std::string>());
  }
  return argv;
}

/// The last "tbeam: …" line of the point's log: the error it ended with.
std::string last_message(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("tbeam:", 0) == 0) last = line.substr(0, 2000);
  return last;
}

/// status from how the child ended and what it wrote.
std::string status_of(const ChildResult& c, const nlohmann::json& out, bool fem_only) {
  if (c.timed_out) return "timed_out";
  if (!c.started || !c.exited) return "crashed";
  switch (c.exit_code) {
    case 0:
      return fem_only ? "ok" : "pass";
    case 1:
      return "fail";
    case 2:
      return "bad_input";
    case 3:
      return out.is_object() && out.value("verdict", "") == "cannot_judge" ? "cannot_judge"
                                                                           : "numerical_error";
    case 4:
      return "io_error";
    default:
      return "crashed";
  }
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

nlohmann::json not_run(const nlohmann::json& p, const std::string& status,
                       const std::string& message) {
  return {{"index", p["index"]},  {"set", p["set"]},    {"status", status},
          {"exit_code", nullptr}, {"message", message}, {"wall_seconds", 0.0}};
}

}  // namespace

nlohmann::json run_sweep_point(const std::string& dir, const nlohmann::json& m, int index,
                               const std::atomic<bool>* stop) {
  if (index < 0 || static_cast<std::size_t>(index) >= m["points"].size())
    throw InputError(
        "N", fmt::format("point {} is not in the sweep (0 … {})", index, m["points"].size() - 1));
  const auto& p = m["points"][static_cast<std::size_t>(index)];
  const std::string base = stem(dir, index);
  if (point_finished(dir, m, index)) return read_json_file(base + ".json");
  nlohmann::json r;
  if (p.contains("refused")) {
    r = not_run(p, "bad_input", p["refused"]["message"].get<std::string>());
  } else if (p.value("over_budget", false)) {
    r = not_run(
        p, "over_budget",
        fmt::format("predicted {:.0f} s, over --budget {} s",
                    p["planned"]["predicted_seconds"].get<double>(), m["budget"].get<double>()));
  } else {
    write_output(base + ".toml", [&](std::ostream& o) { o << p["case"].get<std::string>(); });
    fs::remove(base + ".out.json");
    ChildOptions o;
    o.log_path = base + ".log";
    o.timeout = m["point_timeout"].get<double>();
    o.stop = stop;
    const ChildResult c = run_child(point_command(m, p, base), o);
    if (c.stopped) return nullptr;  // interrupted: the point stays to do
    const nlohmann::json out = read_json_file(base + ".out.json");
    r = {{"index", index},
         {"set", p["set"]},
         {"status", status_of(c, out, m["what"] == "fem")},
         {"exit_code", c.exited ? nlohmann::json(c.exit_code) : nlohmann::json(nullptr)},
         {"signal", c.signal},
         {"wall_seconds", c.wall_seconds},
         {"message", c.timed_out ? fmt::format("stopped after --point-timeout {} s", o.timeout)
                     : !c.error.empty() ? c.error
                                        : last_message(o.log_path)},
         {"result", out}};
    fs::remove(base + ".out.json");
  }
  if (p.contains("planned")) r["planned"] = p["planned"];
  write_output(base + ".json", [&](std::ostream& o) { o << r.dump(1) << '\n'; });
  return r;
}

int run_sweep_local(const std::string& dir, int jobs, const std::atomic<bool>* stop,
                    bool progress) {
  const nlohmann::json m = read_manifest(dir);
  std::vector<int> todo;
  for (const auto& p : m["points"])
    if (!point_finished(dir, m, p["index"].get<int>())) todo.push_back(p["index"].get<int>());
  std::mutex mu;
  std::size_t next = 0;
  int ran = 0;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      int index;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (next >= todo.size() || (stop && stop->load()) || error) return;
        index = todo[next++];
      }
      try {
        const auto r = run_sweep_point(dir, m, index, stop);
        std::lock_guard<std::mutex> lock(mu);
        if (r.is_null()) continue;
        ++ran;
        if (progress)
          fmt::print(stderr, "tbeam sweep: point {} {} ({:.1f} s) — {}/{} done this run\n", index,
                     r["status"].get<std::string>(), r.value("wall_seconds", 0.0), ran,
                     todo.size());
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::max(1, jobs); ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return ran;
}

}  // namespace tbeam::verify
