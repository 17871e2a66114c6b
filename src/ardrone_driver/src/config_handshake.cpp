#include "ardrone_driver/config_handshake.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ardrone_protocol/navdata.h"

namespace ardrone_driver
{
void ConfigHandshake::Params::validate() const
{
  if (!(ack_timeout_s > 0.0 && ack_timeout_s <= 10.0))
  {
    throw std::invalid_argument("config_ack_timeout_s must be in (0, 10] s, got " + std::to_string(ack_timeout_s));
  }
  if (max_attempts < 1 || max_attempts > 100)
  {
    throw std::invalid_argument("config_max_attempts must be in [1, 100], got " + std::to_string(max_attempts));
  }
  if (!(ctrl_resend_period_s > 0.0 && ctrl_resend_period_s <= ack_timeout_s))
  {
    throw std::invalid_argument("config_ctrl_resend_period_s must be in (0, config_ack_timeout_s], got " +
                                std::to_string(ctrl_resend_period_s));
  }
}

ConfigHandshake::ConfigHandshake() : ConfigHandshake(Params{}) {}

ConfigHandshake::ConfigHandshake(const Params& params) : params_(params)
{
  params_.validate();
}

void ConfigHandshake::enqueue(const ConfigEntry& entry)
{
  queue_.push_back(entry);
}

void ConfigHandshake::clear()
{
  queue_.clear();
  phase_ = Phase::kIdle;
  attempts_ = 0;
}

void ConfigHandshake::restart()
{
  phase_ = Phase::kIdle;
  attempts_ = 0;
}

void ConfigHandshake::onNavdataState(uint32_t state)
{
  last_state_ = state;
  have_state_ = true;
  ++updates_;
}

bool ConfigHandshake::ackBit() const
{
  return (last_state_ & ardrone_protocol::kStateCommandAck) != 0;
}

std::vector<ConfigHandshake::Result> ConfigHandshake::takeResults()
{
  std::vector<Result> out;
  out.swap(results_);
  return out;
}

void ConfigHandshake::finish(bool acknowledged)
{
  Result r;
  r.entry = queue_.front();
  r.acknowledged = acknowledged;
  r.attempts = attempts_;
  results_.push_back(r);
  queue_.pop_front();
  (acknowledged ? acknowledged_ : failed_) += 1;
  phase_ = Phase::kIdle;
  attempts_ = 0;
}

ConfigHandshake::Output ConfigHandshake::sendConfig(double now_s)
{
  if (attempts_ > 0)
  {
    ++retries_;
  }
  ++attempts_;
  phase_ = Phase::kAwaitingAck;
  phase_start_s_ = now_s;
  last_send_s_ = now_s;
  sent_at_update_ = updates_;
  Output out;
  out.action = Action::kSendConfig;
  out.entry = queue_.front();
  return out;
}

ConfigHandshake::Output ConfigHandshake::sendCtrl(double now_s)
{
  last_send_s_ = now_s;
  sent_at_update_ = updates_;
  Output out;
  out.action = Action::kSendAckCtrl;
  return out;
}

ConfigHandshake::Output ConfigHandshake::poll(double now_s)
{
  // At most two phase changes per tick (e.g. ACK cleared -> next CONFIG sent).
  for (int step = 0; step < 3; ++step)
  {
    switch (phase_)
    {
      case Phase::kIdle:
        if (queue_.empty() || !have_state_)
        {
          return Output{};
        }
        if (ackBit())
        {
          phase_ = Phase::kClearingStaleAck;
          phase_start_s_ = now_s;
          return sendCtrl(now_s);
        }
        return sendConfig(now_s);

      case Phase::kClearingStaleAck:
        if (freshState() && !ackBit())
        {
          return sendConfig(now_s);
        }
        if (now_s - phase_start_s_ > params_.ack_timeout_s)
        {
          // Bit 6 is stuck: send the CONFIG anyway rather than block the queue.
          return sendConfig(now_s);
        }
        if (now_s - last_send_s_ >= params_.ctrl_resend_period_s)
        {
          return sendCtrl(now_s);
        }
        return Output{};

      case Phase::kAwaitingAck:
        if (freshState() && ackBit())
        {
          phase_ = Phase::kAwaitingAckClear;
          phase_start_s_ = now_s;
          return sendCtrl(now_s);
        }
        if (now_s - phase_start_s_ > params_.ack_timeout_s)
        {
          if (attempts_ < params_.max_attempts)
          {
            return sendConfig(now_s);
          }
          finish(false);
          continue;
        }
        return Output{};

      case Phase::kAwaitingAckClear:
        if (freshState() && !ackBit())
        {
          finish(true);
          continue;
        }
        if (now_s - phase_start_s_ > params_.ack_timeout_s)
        {
          // The drone acknowledged but never cleared bit 6: count it as done.
          finish(true);
          continue;
        }
        if (now_s - last_send_s_ >= params_.ctrl_resend_period_s)
        {
          return sendCtrl(now_s);
        }
        return Output{};
    }
  }
  return Output{};
}

}  // namespace ardrone_driver
