// verify/src/sweep_files.hpp — a sweep directory's files read back
// (sweep_files.cpp). Private to the verify module; read_manifest is public
// (sweep.hpp).
#pragma once

#include <istream>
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

/// "" when `j` is a result of point `index` of the manifest `m`: its index,
/// values and case are the point's, its fields have their types, its status
/// is one the point can have (a refused point only bad_input, a verify
/// sweep's point no fem-only "ok") and agrees with its exit code, verdict
/// and quantities, it was made by the manifest's build and, for another
/// code's file, from the file as it is now; else what is wrong.
std::string point_result_problem(const nlohmann::json& j, const nlohmann::json& m,
                                 std::size_t index);

/// "size:mtime" of another code's result file ("" if it does not exist).
std::string file_stamp(const std::string& path);

/// The result file at `path` of `point`: nullopt when there is none (`why`
/// empty) or it is not a result of this point (`why` says why, naming the
/// file). A FIFO, a directory or an oversized file there is such a file.
std::optional<nlohmann::json> read_point_result(const std::string& path, const nlohmann::json& m,
                                                std::size_t index, std::string& why);

/// FNV-1a 64 of the bytes of `in`, hex: the identity of a build
/// (executable_id) or of a case text (case_id).
std::string content_id(std::istream& in);

/// An identity of a point's case text (FNV-1a 64, hex), kept in its result:
/// a result is this point's only if it was computed from this case.
std::string case_id(const std::string& case_text);

/// Refuses (InputError("DIR", …)) anything but a regular file or nothing at
/// `path`, a file tbeam writes into its own sweep directory: writing into a
/// FIFO or a device there would block or go elsewhere.
void require_own_file(const std::string& path);

}  // namespace tbeam::verify
