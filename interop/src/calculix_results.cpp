// interop/src/calculix_results.cpp — which reader a results path takes, and
// the files it reads beside it (calculix_results.hpp).
#include "tbeam/interop/calculix_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>

#include "calculix_deck_reader.hpp"
#include "calculix_text.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/interop/fe_history.hpp"

namespace tbeam::interop {

using namespace detail;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Results older than their deck are another run's (the deck was rewritten).
void check_not_older(const std::string& path, const std::string& deck_path) {
  std::error_code ec1, ec2;
  const auto results = std::filesystem::last_write_time(path, ec1);
  const auto deck = std::filesystem::last_write_time(deck_path, ec2);
  if (!ec1 && !ec2 && results < deck)
    throw InputError(kFlag, fmt::format("'{}' is older than its deck '{}': the deck was "
                                        "written again after the run; run ccx again",
                                        path, deck_path));
}

}  // namespace

bool is_calculix_results(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".frd") return true;
  if (ext != ".dat") return false;
  std::error_code ec;  // a pipe is not read twice: it is read as a tbeam history
  const auto type = std::filesystem::status(path, ec).type();
  if (type != std::filesystem::file_type::regular && type != std::filesystem::file_type::not_found)
    return false;
  std::ifstream in(path, std::ios::binary);  // a tbeam FE history may be named *.dat
  std::string head(32, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return !starts_as_fe_history(head);
}

bool is_calculix_dat(const std::string& path) {
  return lower_extension(path) == ".dat" && is_calculix_results(path);
}

std::vector<std::string> fe_results_inputs(const std::string& path) {
  if (!is_calculix_results(path)) return {path};
  return {path, calculix_run_info_path(path), calculix_deck_path(path)};
}

ExternalHistory read_calculix_results(const std::string& path, const CalculixRunInfo& info) {
  // Regular files only: their dates are compared, and a FIFO is never waited on.
  InputFile results(path, kFlag, true);
  std::istream& in = results.stream();
  const std::string deck_path = calculix_deck_path(path);
  std::error_code ec;
  const bool has_deck = std::filesystem::exists(deck_path, ec);
  const auto deck = has_deck ? std::make_unique<InputFile>(deck_path, kFlag, true) : nullptr;
  if (lower_extension(path) == ".frd") {
    if (!deck) return read_calculix_frd(in, path, info);
    check_not_older(path, deck_path);
    const Deck d = read_deck(deck->stream(), deck_path);
    check_deck_increment(d, info.dt, deck_path, calculix_run_info_path(path));
    // The .frd must list exactly the nodes the deck asked for (a node taken
    // out of every block is otherwise a smaller, self-consistent mesh).
    const auto output =
        d.node_file_set.empty() ? std::vector<long>() : set_nodes(d, d.node_file_set, deck_path);
    return read_calculix_frd(in, path, info, &d.x_of, deck_path,
                             output.empty() ? nullptr : &output);
  }
  if (!deck)
    throw InputError(kFlag, fmt::format("cannot open the deck '{}': a .dat has no node "
                                        "coordinates, they are read from the deck's *NODE lines",
                                        deck_path));
  check_not_older(path, deck_path);
  return read_calculix_dat(in, path, deck->stream(), deck_path, info);
}

}  // namespace tbeam::interop
