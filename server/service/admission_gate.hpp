#pragma once
// Bounds synchronous work (renders, tables): at most `slots` run at once and at most `waiting`
// wait for a slot; a request beyond both is refused at once (the caller answers 429), so a
// burst can neither oversubscribe the cores nor pile up unbounded handler threads.
#include <condition_variable>
#include <mutex>

namespace glint::service {

class AdmissionGate {
 public:
  AdmissionGate(int slots, int waiting) : slots_(slots), waiting_cap_(waiting) {}

  class Ticket {
   public:
    explicit Ticket(AdmissionGate* g = nullptr) : g_(g) {}
    Ticket(Ticket&& o) noexcept : g_(o.g_) { o.g_ = nullptr; }
    Ticket& operator=(Ticket&&) = delete;
    ~Ticket() {
      if (g_) g_->release();
    }
    explicit operator bool() const { return g_ != nullptr; }

   private:
    AdmissionGate* g_;
  };

  /// A ticket holding a slot, or an empty one when the waiting room is full.
  Ticket enter() {
    std::unique_lock<std::mutex> lk(mu_);
    if (running_ >= slots_ && waiting_ >= waiting_cap_) return Ticket();
    ++waiting_;
    cv_.wait(lk, [&] { return running_ < slots_; });
    --waiting_;
    ++running_;
    return Ticket(this);
  }
  int running() const {
    std::lock_guard<std::mutex> lk(mu_);
    return running_;
  }
  int waiting() const {
    std::lock_guard<std::mutex> lk(mu_);
    return waiting_;
  }

 private:
  void release() {
    {
      std::lock_guard<std::mutex> lk(mu_);
      --running_;
    }
    cv_.notify_one();
  }
  const int slots_, waiting_cap_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  int running_ = 0, waiting_ = 0;
};

}  // namespace glint::service
