#include "server/service/service_config.hpp"

namespace glint::service {

nlohmann::json ServiceConfig::describe() const {
  return {{"host", host},
          {"port", port},
          {"data_dir", data_dir},
          {"assets_dir", assets_dir},
          {"workers", workers},
          {"job_threads", job_threads},
          {"queue", queue},
          {"render_slots", render_slots},
          {"asset_cache", asset_cache},
          {"render_queue", render_queue},
          {"max_body_bytes", max_body_bytes},
          {"max_work_samples", max_work_samples},
          {"max_render_samples", max_render_samples},
          {"max_table_rows", max_table_rows},
          {"wait_s", wait_s},
          {"job_timeout_s", job_timeout_s},
          {"request_timeout_s", request_timeout_s},
          {"grace_s", grace_s},
          {"retention_hours", retention_hours},
          {"retention_bytes", retention_bytes},
          {"cors_origin", cors_origin},
          {"token", token.empty() ? "not set" : "set (GLINT_API_TOKEN)"}};
}

}  // namespace glint::service
