#include "hins/platform/realtime.hpp"

#include <cerrno>
#include <cstring>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

namespace hins::platform {

RealtimeResult enter_realtime(int priority) {
  RealtimeResult r;
  r.priority = priority;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.memory_locked = true;
  } else {
    r.warning += std::string("mlockall refused (") + std::strerror(errno) + "): pages may fault in the loop";
  }
  if (priority <= 0) return r;
  sched_param sp{};
  sp.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc == 0) {
    r.fifo = true;
  } else {
    if (!r.warning.empty()) r.warning += "; ";
    r.warning += std::string("SCHED_FIFO ") + std::to_string(priority) + " refused (" + std::strerror(rc) +
                 "): running on the normal scheduler";
  }
  return r;
}

}  // namespace hins::platform
