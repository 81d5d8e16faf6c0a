#pragma once
// Errors of Glint. User input errors are InputError (exit 2): a code from the one vocabulary
// below, the JSON pointer (or other locator) of the offending field, and a message saying what
// was expected and what was found. A failure of the computation for valid input is
// ComputeError (exit 3). Invariants of our own code are GLINT_CHECK assertions: they throw
// InternalError (exit 4, "a bug in Glint"), never InputError.
//
// The codes are public (CLI `validate --json`, the HTTP API): docs/errors.md lists them, and
// tests/dynamics/test_error_codes.cpp checks that the list and this table agree. Add a code
// only when no existing one fits; the locator (`where`) says which field, flag or file.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace glint {

enum class ErrorCode : std::uint8_t {
  // Input errors (InputError, exit 2)
  invalid_json,           // not valid JSON (syntax), with line:column
  wrong_type,             // a JSON value or flag of the wrong type (number where a string is expected, ...)
  missing_field,          // a required field, value or option is absent
  unknown_field,          // a field that is not part of the schema
  invalid_value,          // a value of the right type that is not allowed (bad enum name, bad format)
  out_of_range,           // a number outside its documented range (incl. joint limits, table spans)
  not_increasing,         // times/epochs that must increase strictly
  duplicate,              // a name listed twice
  conflicting_fields,     // two fields (or options) that exclude each other were both given
  inconsistent,           // values of several fields that disagree (cadence > duration, max_spp < spp, sizes)
  ambiguous,              // the input matches more than one item (choose one)
  file_not_found,         // a file or folder that does not exist or cannot be opened for reading
  invalid_file,           // a data file whose content is malformed (tables, kernels, images)
  unsupported_format,     // a "schema"/"format" version string Glint does not read
  io_error,               // a file that cannot be created or written (also ComputeError: disk full)
  invalid_date,           // an ISO 8601 UTC date that cannot be parsed or is out of range
  invalid_tle,            // a two-line element set that cannot be parsed (checksum, columns)
  invalid_model,          // a model descriptor/mesh that is inconsistent (indices, normals, degenerate)
  invalid_mesh,           // a mesh file that cannot be imported, or not a closed outward surface
  invalid_inertia,        // an inertia tensor that is not symmetric positive definite or not physical
  inconsistent_elements,  // tumbling elements that no rigid body satisfies
  separatrix,             // tumbling elements on the separatrix (no unique motion)
  unknown_band,           // a band name not in the band table
  unknown_joint,          // a joint name the model does not have
  unknown_material,       // a material name not in the material library / descriptor
  unknown_model,          // a model or preset name not in the models folder
  unknown_part,           // a part name the model does not have
  unknown_preset,         // a preset name the model does not have
  unknown_site,           // a site name not in the site list
  unknown_norad,          // no element set with that catalogue number
  invalid_scenario,       // summary of `glint validate`: some scenarios are invalid
  too_deep,               // JSON nested deeper than the limit (docs/limits.md)
  not_a_regular_file,     // a device, pipe, socket or folder where a file is expected
  file_too_large,         // an input file over its size limit (docs/limits.md)
  path_outside_model,     // a model's mesh, buffer or material file outside the model's folder
  budget_exceeded,        // work or memory beyond a documented budget (compute, dense history; docs/limits.md)
  output_busy,            // another run holds the output folder's lock
  // Computation failures (ComputeError, exit 3)
  time_conversion,        // ERFA refused a time-scale conversion
  outside_span,           // an epoch outside a propagated or tabulated attitude span
  spk_coverage,           // an epoch outside the SPK kernel's coverage
  spk_chain,              // the SPK segment centres do not chain to the solar-system barycentre
  embree,                 // Embree failed (device creation, scene build)
  opengl,                 // OSMesa/OpenGL failed (no context, unsupported version, GL error)
  sgp4_mean_eccentricity,      // SGP4 status 1
  sgp4_mean_motion,            // SGP4 status 2
  sgp4_perturbed_eccentricity, // SGP4 status 3
  sgp4_semi_latus_rectum,      // SGP4 status 4
  sgp4_suborbital_epoch,       // SGP4 status 5 (kept for the numbering, never raised)
  sgp4_decayed,                // SGP4 status 6
  sgp4_time_out_of_range,      // Glint's guard: tsince not finite or too far from the epoch
  // Bugs in Glint (InternalError from GLINT_CHECK, exit 4)
  internal,
};

enum class ErrorKind : std::uint8_t { input, compute, internal };

struct ErrorCodeInfo {
  ErrorCode code;
  std::string_view name;
  ErrorKind kind;  // the exception that normally carries it (io_error may be either)
};

/// The one table of codes, in enum order (a static_assert checks it).
inline constexpr std::array<ErrorCodeInfo, 51> kErrorCodes = {{
    {ErrorCode::invalid_json, "invalid_json", ErrorKind::input},
    {ErrorCode::wrong_type, "wrong_type", ErrorKind::input},
    {ErrorCode::missing_field, "missing_field", ErrorKind::input},
    {ErrorCode::unknown_field, "unknown_field", ErrorKind::input},
    {ErrorCode::invalid_value, "invalid_value", ErrorKind::input},
    {ErrorCode::out_of_range, "out_of_range", ErrorKind::input},
    {ErrorCode::not_increasing, "not_increasing", ErrorKind::input},
    {ErrorCode::duplicate, "duplicate", ErrorKind::input},
    {ErrorCode::conflicting_fields, "conflicting_fields", ErrorKind::input},
    {ErrorCode::inconsistent, "inconsistent", ErrorKind::input},
    {ErrorCode::ambiguous, "ambiguous", ErrorKind::input},
    {ErrorCode::file_not_found, "file_not_found", ErrorKind::input},
    {ErrorCode::invalid_file, "invalid_file", ErrorKind::input},
    {ErrorCode::unsupported_format, "unsupported_format", ErrorKind::input},
    {ErrorCode::io_error, "io_error", ErrorKind::input},
    {ErrorCode::invalid_date, "invalid_date", ErrorKind::input},
    {ErrorCode::invalid_tle, "invalid_tle", ErrorKind::input},
    {ErrorCode::invalid_model, "invalid_model", ErrorKind::input},
    {ErrorCode::invalid_mesh, "invalid_mesh", ErrorKind::input},
    {ErrorCode::invalid_inertia, "invalid_inertia", ErrorKind::input},
    {ErrorCode::inconsistent_elements, "inconsistent_elements", ErrorKind::input},
    {ErrorCode::separatrix, "separatrix", ErrorKind::input},
    {ErrorCode::unknown_band, "unknown_band", ErrorKind::input},
    {ErrorCode::unknown_joint, "unknown_joint", ErrorKind::input},
    {ErrorCode::unknown_material, "unknown_material", ErrorKind::input},
    {ErrorCode::unknown_model, "unknown_model", ErrorKind::input},
    {ErrorCode::unknown_part, "unknown_part", ErrorKind::input},
    {ErrorCode::unknown_preset, "unknown_preset", ErrorKind::input},
    {ErrorCode::unknown_site, "unknown_site", ErrorKind::input},
    {ErrorCode::unknown_norad, "unknown_norad", ErrorKind::input},
    {ErrorCode::invalid_scenario, "invalid_scenario", ErrorKind::input},
    {ErrorCode::too_deep, "too_deep", ErrorKind::input},
    {ErrorCode::not_a_regular_file, "not_a_regular_file", ErrorKind::input},
    {ErrorCode::file_too_large, "file_too_large", ErrorKind::input},
    {ErrorCode::path_outside_model, "path_outside_model", ErrorKind::input},
    {ErrorCode::budget_exceeded, "budget_exceeded", ErrorKind::input},
    {ErrorCode::output_busy, "output_busy", ErrorKind::input},
    {ErrorCode::time_conversion, "time_conversion", ErrorKind::compute},
    {ErrorCode::outside_span, "outside_span", ErrorKind::compute},
    {ErrorCode::spk_coverage, "spk_coverage", ErrorKind::compute},
    {ErrorCode::spk_chain, "spk_chain", ErrorKind::compute},
    {ErrorCode::embree, "embree", ErrorKind::compute},
    {ErrorCode::opengl, "opengl", ErrorKind::compute},
    {ErrorCode::sgp4_mean_eccentricity, "sgp4_mean_eccentricity", ErrorKind::compute},
    {ErrorCode::sgp4_mean_motion, "sgp4_mean_motion", ErrorKind::compute},
    {ErrorCode::sgp4_perturbed_eccentricity, "sgp4_perturbed_eccentricity", ErrorKind::compute},
    {ErrorCode::sgp4_semi_latus_rectum, "sgp4_semi_latus_rectum", ErrorKind::compute},
    {ErrorCode::sgp4_suborbital_epoch, "sgp4_suborbital_epoch", ErrorKind::compute},
    {ErrorCode::sgp4_decayed, "sgp4_decayed", ErrorKind::compute},
    {ErrorCode::sgp4_time_out_of_range, "sgp4_time_out_of_range", ErrorKind::compute},
    {ErrorCode::internal, "internal", ErrorKind::internal},
}};

namespace detail {
constexpr bool error_table_in_enum_order() {
  for (std::size_t i = 0; i < kErrorCodes.size(); ++i)
    if (static_cast<std::size_t>(kErrorCodes[i].code) != i) return false;
  return static_cast<std::size_t>(ErrorCode::internal) + 1 == kErrorCodes.size();
}
}  // namespace detail
static_assert(detail::error_table_in_enum_order(), "kErrorCodes must list every ErrorCode once, in enum order");

/// The public name of a code ("invalid_value").
constexpr std::string_view to_string(ErrorCode c) { return kErrorCodes[static_cast<std::size_t>(c)].name; }

/// The code of a public name, if it is one.
constexpr std::optional<ErrorCode> error_code_from_string(std::string_view name) {
  for (const auto& e : kErrorCodes)
    if (e.name == name) return e.code;
  return std::nullopt;
}

class InputError : public std::runtime_error {
 public:
  /// where: JSON pointer ("/time/cadence_s"), a CLI flag ("--sun-dir") or a file location
  /// ("tle line 2, columns 9-16").
  InputError(ErrorCode code, std::string where, std::string message)
      : std::runtime_error(where.empty() ? message : where + ": " + message),
        code_(code), where_(std::move(where)), message_(std::move(message)) {}

  ErrorCode code() const noexcept { return code_; }
  std::string_view code_name() const noexcept { return to_string(code_); }
  const std::string& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

 private:
  ErrorCode code_;
  std::string where_;
  std::string message_;
};

/// A failure of the computation for valid input (e.g. SGP4 decay, integrator step underflow).
class ComputeError : public std::runtime_error {
 public:
  ComputeError(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }
  std::string_view code_name() const noexcept { return to_string(code_); }

 private:
  ErrorCode code_;
};

/// A broken invariant of Glint's own code (a bug, not bad input): exit 4.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
  static constexpr ErrorCode code() noexcept { return ErrorCode::internal; }
};

namespace detail {
[[noreturn]] inline void check_failed(const char* cond, const std::string& msg, const char* file, int line) {
  throw InternalError(msg + " [GLINT_CHECK(" + cond + ") failed at " + file + ":" + std::to_string(line) + "]");
}
}  // namespace detail

}  // namespace glint

/// Asserts an invariant of Glint's own code; msg is any expression convertible to std::string,
/// evaluated only on failure. Kept in Release builds: the checks guard cheap preconditions.
#define GLINT_CHECK(cond, msg)                                                          \
  do {                                                                                  \
    if (!(cond)) ::glint::detail::check_failed(#cond, std::string(msg), __FILE__, __LINE__); \
  } while (0)
