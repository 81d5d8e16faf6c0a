#pragma once
// What the service refuses before any work: ids that are not ids, names that could walk the
// file system, and scenarios that name files on the server (a request never chooses a server
// path — tabulated attitudes, meshes and TLE files are for the command line).
#include <nlohmann/json.hpp>

#include <string>

namespace glint::service {

/// Job ids are 32 lower-case hex digits (128 random bits).
bool is_job_id(const std::string& s);
/// A fresh random job id.
std::string new_job_id();
/// Model, band and site names: [A-Za-z0-9_.:-]{1,64}, not starting with '.', no "..".
/// ApiError 400 "invalid_name" naming `field` otherwise.
void check_name(const std::string& name, const std::string& field);
/// ApiError 400 "file_reference_refused" naming the JSON pointer of the first key that names a
/// file ("file", "path", "mesh", "*_file", "*_path", "tle_file") anywhere in `doc`.
void refuse_file_references(const nlohmann::json& doc, const std::string& base_pointer = "");
/// Parses a request body as JSON (ApiError 400 invalid_json, as the CLI words it).
nlohmann::json parse_body(const std::string& body);

}  // namespace glint::service
