#pragma once
// Errors of the HTTP API: every failure is `{"error": {"code", "message", "field"}}` with its
// HTTP status. InputError from the shared code keeps its code, field and message, so a bad
// scenario reads the same over HTTP as on the command line.
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "server/http/http_types.hpp"

namespace glint::service {

class ApiError : public std::runtime_error {
 public:
  ApiError(int status, std::string code, std::string message, std::string field = "")
      : std::runtime_error(message), status_(status), code_(std::move(code)), field_(std::move(field)) {}
  int status() const noexcept { return status_; }
  const std::string& code() const noexcept { return code_; }
  const std::string& field() const noexcept { return field_; }

 private:
  int status_;
  std::string code_, field_;
};

nlohmann::json error_body(const std::string& code, const std::string& message, const std::string& field);
http::HttpResponse error_response(int status, const std::string& code, const std::string& message,
                                  const std::string& field = "");
http::HttpResponse json_response(int status, const nlohmann::json& body);

/// Runs `fn`, mapping ApiError, InputError (400), ComputeError (500, code kept) and anything
/// else (500 "internal") to error responses.
template <class Fn>
http::HttpResponse guarded(Fn&& fn);

}  // namespace glint::service

#include "server/service/api_error_inl.hpp"
