#pragma once
#include "dynamics/core/error.hpp"
#include "server/service/api_error.hpp"

namespace glint::service {

template <class Fn>
http::HttpResponse guarded(Fn&& fn) {
  try {
    return fn();
  } catch (const ApiError& e) {
    return error_response(e.status(), e.code(), e.what(), e.field());
  } catch (const InputError& e) {
    return error_response(400, std::string(e.code_name()), e.message(), e.where());
  } catch (const ComputeError& e) {
    return error_response(500, std::string(e.code_name()), e.what());
  } catch (const std::exception& e) {
    return error_response(500, "internal", std::string("internal error: ") + e.what());
  }
}

}  // namespace glint::service
