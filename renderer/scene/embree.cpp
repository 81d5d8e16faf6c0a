#include "renderer/scene/embree.hpp"

#include <string>

#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"

namespace glint::render {

namespace {
const char* error_name(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "?";
}

void on_device_error(void*, RTCError code, const char* message) {
  log::error("embree: ", error_name(code), ": ", message ? message : "");
}
}  // namespace

DeviceHandle make_embree_device() {
  RTCDevice d = rtcNewDevice("verbose=0");
  if (!d) throw ComputeError(ErrorCode::embree, std::string("cannot create an Embree device: ") +
                                                  error_name(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(d, on_device_error, nullptr);
  return DeviceHandle(d);
}

void check_embree(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) throw ComputeError(ErrorCode::embree, std::string(what) + ": Embree error: " + error_name(e));
}

}  // namespace glint::render
