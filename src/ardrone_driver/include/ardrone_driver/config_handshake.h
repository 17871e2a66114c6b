#ifndef ARDRONE_DRIVER_CONFIG_HANDSHAKE_H
#define ARDRONE_DRIVER_CONFIG_HANDSHAKE_H

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace ardrone_driver
{
// One drone configuration write, e.g. {"control:outdoor", "FALSE"}. with_ids: precede the CONFIG
// with AT*CONFIG_IDS (multiconfig keys).
struct ConfigEntry
{
  std::string key;
  std::string value;
  bool with_ids = false;
};

// The config ACK handshake (docs/PROTOCOL.md §2.4) as a state machine on explicit time:
//   idle -> (ACK bit 6 still set? send AT*CTRL=5 until it clears) -> send CONFIG -> wait for bit 6
//   -> send AT*CTRL=5 until bit 6 clears -> done, next entry.
// One config is in flight at a time. A CONFIG that is not acknowledged within ack_timeout_s is
// re-sent, up to max_attempts in total, then reported as failed. Only navdata states received
// after a command was sent count as its answer.
class ConfigHandshake
{
public:
  struct Params
  {
    double ack_timeout_s = 0.5;          // wait for bit 6 after a CONFIG (node-ar-drone: 500 ms)
    int max_attempts = 4;                // CONFIG sends per entry before it is reported failed
    double ctrl_resend_period_s = 0.05;  // AT*CTRL=5 repeat period while waiting for bit 6 to clear
    void validate() const;
  };

  enum class Phase
  {
    kIdle,
    kClearingStaleAck,  // bit 6 was set before our CONFIG: clearing it first
    kAwaitingAck,
    kAwaitingAckClear,
  };

  enum class Action
  {
    kNone,
    kSendConfig,   // send `entry` (CONFIG_IDS first if entry.with_ids)
    kSendAckCtrl,  // send AT*CTRL=seq,5,0
  };

  struct Output
  {
    Action action = Action::kNone;
    ConfigEntry entry;
  };

  struct Result
  {
    ConfigEntry entry;
    bool acknowledged = false;
    int attempts = 0;
  };

  ConfigHandshake();
  explicit ConfigHandshake(const Params& params);

  void enqueue(const ConfigEntry& entry);
  // Drop every queued and in-flight entry.
  void clear();
  // Forget the in-flight exchange (e.g. after a link loss) and start it again, attempts reset.
  void restart();

  // The state word of every accepted navdata packet, in arrival order.
  void onNavdataState(uint32_t state);
  // Called on every AT tick: what to send now.
  Output poll(double now_s);
  // Finished entries since the last call, oldest first.
  std::vector<Result> takeResults();

  Phase phase() const
  {
    return phase_;
  }
  size_t pending() const
  {
    return queue_.size();
  }
  bool busy() const
  {
    return !queue_.empty();
  }
  uint64_t acknowledgedCount() const
  {
    return acknowledged_;
  }
  uint64_t failedCount() const
  {
    return failed_;
  }
  uint64_t retryCount() const
  {
    return retries_;
  }

private:
  bool freshState() const
  {
    return have_state_ && updates_ > sent_at_update_;
  }
  bool ackBit() const;
  void finish(bool acknowledged);
  Output sendConfig(double now_s);
  Output sendCtrl(double now_s);

  Params params_;
  std::deque<ConfigEntry> queue_;
  std::vector<Result> results_;
  Phase phase_ = Phase::kIdle;
  uint32_t last_state_ = 0;
  bool have_state_ = false;
  uint64_t updates_ = 0;
  uint64_t sent_at_update_ = 0;
  double phase_start_s_ = 0.0;
  double last_send_s_ = 0.0;
  int attempts_ = 0;
  uint64_t acknowledged_ = 0;
  uint64_t failed_ = 0;
  uint64_t retries_ = 0;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_CONFIG_HANDSHAKE_H
