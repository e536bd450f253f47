// verify/src/sweep_files.hpp — a sweep directory's files read back
// (sweep_files.cpp). Private to the verify module; read_manifest is public
// (sweep.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace tbeam::verify {

/// parse_json_text (core/json.hpp): strict, no NUL, at most 32 deep;
/// InputError("DIR", …) naming `where` otherwise.
nlohmann::json parse_sweep_json(const std::string& text, const std::string& where);

/// A manifest from its text, every field checked (InputError("DIR", …)
/// naming `where` and the field).
nlohmann::json parse_manifest(const std::string& text, const std::string& where);

/// "" when `j` is a result of the manifest point `point` whose fields are of
/// their types and whose status agrees with its exit code and verdict; else
/// what is wrong.
std::string point_result_problem(const nlohmann::json& j, const nlohmann::json& point);

/// The result file at `path` of `point`: nullopt when there is none (`why`
/// empty) or it is not a result of this point (`why` says why, naming the
/// file). A FIFO, a directory or an oversized file there is such a file.
std::optional<nlohmann::json> read_point_result(const std::string& path,
                                                const nlohmann::json& point, std::string& why);

/// An identity of a point's case text (FNV-1a 64, hex), kept in its result:
/// a result is this point's only if it was computed from this case.
std::string case_id(const std::string& case_text);

/// Refuses (InputError("DIR", …)) anything but a regular file or nothing at
/// `path`, a file tbeam writes into its own sweep directory: writing into a
/// FIFO or a device there would block or go elsewhere.
void require_own_file(const std::string& path);

}  // namespace tbeam::verify
