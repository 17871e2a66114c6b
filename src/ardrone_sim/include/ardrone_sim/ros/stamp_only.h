#ifndef ARDRONE_SIM_ROS_STAMP_ONLY_H
#define ARDRONE_SIM_ROS_STAMP_ONLY_H

#include <cstdint>

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <ros/time.h>

namespace ardrone_sim
{
// A subscriber-side message type that accepts any topic (MD5 and type "*", as rosbag's and
// topic_tools' generic subscribers do) and reads only the std_msgs/Header every stamped message
// starts with: seq, stamp. Whether the publisher's type really starts with a Header is for the
// subscriber to check in the connection header (lockstep: SimNode::ackCallback).
struct StampOnly
{
  std::uint32_t seq = 0;
  ros::Time stamp;
  bool complete = false;  // false: the message was shorter than a header's seq and stamp
};

}  // namespace ardrone_sim

namespace ros
{
namespace message_traits
{
template <>
struct MD5Sum<ardrone_sim::StampOnly>
{
  static const char* value()
  {
    return "*";
  }
  static const char* value(const ardrone_sim::StampOnly&)
  {
    return value();
  }
};

template <>
struct DataType<ardrone_sim::StampOnly>
{
  static const char* value()
  {
    return "*";
  }
  static const char* value(const ardrone_sim::StampOnly&)
  {
    return value();
  }
};

template <>
struct Definition<ardrone_sim::StampOnly>
{
  static const char* value()
  {
    return "";
  }
  static const char* value(const ardrone_sim::StampOnly&)
  {
    return value();
  }
};
}  // namespace message_traits

namespace serialization
{
template <>
struct Serializer<ardrone_sim::StampOnly>
{
  template <typename Stream>
  inline static void write(Stream&, const ardrone_sim::StampOnly&)
  {
  }

  template <typename Stream>
  inline static void read(Stream& stream, ardrone_sim::StampOnly& m)
  {
    constexpr std::uint32_t kHeaderBytes = 12;  // uint32 seq, uint32 sec, uint32 nsec
    m.complete = stream.getLength() >= kHeaderBytes;
    if (!m.complete)
    {
      return;
    }
    std::uint32_t sec = 0;
    std::uint32_t nsec = 0;
    stream.next(m.seq);
    stream.next(sec);
    stream.next(nsec);
    m.stamp = ros::Time(sec, nsec);
  }

  inline static std::uint32_t serializedLength(const ardrone_sim::StampOnly&)
  {
    return 0;
  }
};
}  // namespace serialization
}  // namespace ros

#endif  // ARDRONE_SIM_ROS_STAMP_ONLY_H
