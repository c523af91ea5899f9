#pragma once
// struct can_frame <-> CanMessage, shared by the channel and the virtual bus.

#include <linux/can.h>

#include <cstring>

#include "telecosim/hardware/telehandler_protocol.hpp"

namespace telecosim::hardware {

inline can_frame to_can_frame(const CanMessage& m) {
  can_frame frame{};
  frame.can_id = m.extended ? (m.id & CAN_EFF_MASK) | CAN_EFF_FLAG : m.id & CAN_SFF_MASK;
  frame.can_dlc = m.length;
  std::memcpy(frame.data, m.data.data(), 8);
  return frame;
}

inline CanMessage from_can_frame(const can_frame& frame) {
  CanMessage m;
  m.extended = (frame.can_id & CAN_EFF_FLAG) != 0;
  m.id = frame.can_id & (m.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  m.length = frame.can_dlc;
  std::memcpy(m.data.data(), frame.data, 8);
  return m;
}

}  // namespace telecosim::hardware
