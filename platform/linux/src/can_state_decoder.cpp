#include <linux/can.h>
#include <linux/can/error.h>

#include "hins/platform/socketcan.hpp"

namespace hins::platform {

RawKind CanStateDecoder::take(const RawCanFrame& f, hal::CanFrame& out) {
  if ((f.can_id & CAN_ERR_FLAG) != 0) {
    ++error_frames_;
    const std::uint32_t cls = f.can_id & CAN_ERR_MASK;
    if ((cls & CAN_ERR_CRTL) != 0 && f.len >= 2) {
      const std::uint8_t s = f.data[1];
      if ((s & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) c_.error_passive = true;
#ifdef CAN_ERR_CRTL_ACTIVE
      if ((s & CAN_ERR_CRTL_ACTIVE) != 0) c_.error_passive = false;
#endif
    }
    // The controllers that report them put the error counters in data[6] (TX) and data[7]
    // (RX); CAN_ERR_CNT flags it on newer kernels.
    if (f.len >= 8 && (f.data[6] != 0 || f.data[7] != 0
#ifdef CAN_ERR_CNT
                       || (cls & CAN_ERR_CNT) != 0
#endif
                       )) {
      c_.tx_errors = f.data[6];
      c_.rx_errors = f.data[7];
    }
    if ((cls & CAN_ERR_BUSOFF) != 0) {
      if (!c_.bus_off) ++bus_offs_;
      c_.bus_off = true;
    }
    if ((cls & CAN_ERR_RESTARTED) != 0) {
      ++restarts_;
      c_.bus_off = false;
      c_.error_passive = false;
      c_.tx_errors = 0;
      c_.rx_errors = 0;
    }
    return RawKind::error;
  }
  if ((f.can_id & CAN_RTR_FLAG) != 0) return RawKind::remote;
  out = hal::CanFrame{};
  out.extended = (f.can_id & CAN_EFF_FLAG) != 0;
  out.id = f.can_id & (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  out.dlc = f.len > 8 ? 8 : f.len;
  for (int i = 0; i < out.dlc; ++i) out.data[static_cast<std::size_t>(i)] = f.data[i];
  return RawKind::data;
}

bool CanStateDecoder::to_raw(const hal::CanFrame& in, RawCanFrame& out) {
  if (in.dlc > 8) return false;
  if (in.extended ? in.id > CAN_EFF_MASK : in.id > CAN_SFF_MASK) return false;
  out = RawCanFrame{};
  out.can_id = in.id | (in.extended ? CAN_EFF_FLAG : 0u);
  out.len = in.dlc;
  for (int i = 0; i < in.dlc; ++i) out.data[i] = in.data[static_cast<std::size_t>(i)];
  return true;
}

}  // namespace hins::platform
