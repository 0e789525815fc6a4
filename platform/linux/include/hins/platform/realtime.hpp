#pragma once
// The 100 Hz thread's real-time set-up: all memory locked (mlockall: no page fault in the loop)
// and SCHED_FIFO at the board file's priority. Either may be refused (no CAP_SYS_NICE /
// CAP_IPC_LOCK, RLIMIT_RTPRIO 0, a container): the firmware then runs on the normal scheduler
// with a warning, and the tick's missed-tick count shows what that costs.
#include <string>

namespace hins::platform {

struct RealtimeResult {
  bool memory_locked = false;
  bool fifo = false;
  int priority = 0;
  std::string warning;  // empty when everything was granted
};

// Applies to the calling thread (threads started before keep the normal scheduler: start the
// recorder's writer first). priority 0: leave the scheduler alone.
RealtimeResult enter_realtime(int priority);

}  // namespace hins::platform
