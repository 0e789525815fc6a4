#include "hins/sim/status_screen.hpp"

#include <cstdarg>
#include <cstdio>

namespace hins::sim {

using telemetry::MessageId;

namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char b[512];
  va_list a;
  va_start(a, f);
  std::vsnprintf(b, sizeof b, f, a);
  va_end(a);
  return b;
}

std::string flags(const MessageStats& s, std::size_t first) {
  static constexpr const char* kNames[] = {"att", "rates", "vel", "pos"};
  std::string t;
  for (std::size_t i = 0; i < 4; ++i)
    if (s.values[first + i] != 0) t += std::string(t.empty() ? "" : ",") + kNames[i];
  return t.empty() ? "none" : t;
}

std::string solution_line(const TelemetryMonitor& m, const char* label, MessageId att, MessageId rate, MessageId vel,
                          MessageId lat, MessageId lon, MessageId alt) {
  auto v = [&](MessageId id, std::size_t i) { return m.stats(id).values[i]; };
  if (m.stats(att).frames == 0 && m.stats(lat).frames == 0) return fmt("%-4s (nothing received)\n", label);
  return fmt("%-4s lat %12.7f  lon %12.7f deg  h %9.2f m | v NED %8.2f %8.2f %8.2f m/s\n"
             "     roll %8.2f pitch %7.2f yaw %8.2f deg | p %7.1f q %7.2f r %7.2f deg/s\n",
             label, v(lat, 0), v(lon, 0), v(alt, 0), v(vel, 0), v(vel, 1), v(vel, 2), v(att, 0), v(att, 1), v(att, 2),
             v(rate, 0), v(rate, 1), v(rate, 2));
}

}  // namespace

std::string render_status(const TelemetryMonitor& m, const StatusContext& ctx) {
  std::string t = fmt("hins-tlm  %s   t %.3f s   frames %llu (foreign %llu)   events: crc %llu, length %llu, "
                      "counter %llu, gap %llu, stale tov %llu\n",
                      ctx.source.c_str(), static_cast<double>(ctx.now_us) * 1e-6,
                      static_cast<unsigned long long>(m.total_frames()), static_cast<unsigned long long>(m.foreign_frames()),
                      static_cast<unsigned long long>(m.event_count(LinkEventKind::bad_checksum)),
                      static_cast<unsigned long long>(m.event_count(LinkEventKind::wrong_length)),
                      static_cast<unsigned long long>(m.event_count(LinkEventKind::counter_jump)),
                      static_cast<unsigned long long>(m.event_count(LinkEventKind::gap)),
                      static_cast<unsigned long long>(m.event_count(LinkEventKind::stale_solution)));
  const MessageStats& nav = m.stats(MessageId::nav);
  const MessageStats& mode = m.stats(MessageId::mode);
  t += fmt("NAV  tov %.6f s  source %s  valid %s\n", nav.values[0], value_name(MessageId::nav, 1, nav.values[1]),
           flags(nav, 2).c_str());
  t += fmt("MODE %s  roll correction %s  %s | autonomous %s (%s) | corrected %s (%s)\n",
           value_name(MessageId::mode, 0, mode.values[0]), value_name(MessageId::mode, 2, mode.values[2]),
           mode.values[3] != 0 ? "IN FLIGHT" : "on ground", value_name(MessageId::mode, 4, mode.values[4]),
           flags(mode, 5).c_str(), value_name(MessageId::mode, 9, mode.values[9]), flags(mode, 10).c_str());
  t += solution_line(m, "SEL", MessageId::att_sel, MessageId::rate_sel, MessageId::vel_sel, MessageId::lat_sel,
                     MessageId::lon_sel, MessageId::alt_sel);
  t += solution_line(m, "AUT", MessageId::att_aut, MessageId::rate_aut, MessageId::vel_aut, MessageId::lat_aut,
                     MessageId::lon_aut, MessageId::alt_aut);
  t += solution_line(m, "COR", MessageId::att_cor, MessageId::rate_cor, MessageId::vel_cor, MessageId::lat_cor,
                     MessageId::lon_cor, MessageId::alt_cor);
  const auto& h = m.stats(MessageId::health).values;
  const auto& f = m.stats(MessageId::faults).values;
  const auto& s = m.stats(MessageId::sched).values;
  const auto& hb = m.stats(MessageId::heartbeat).values;
  const auto& ck = m.stats(MessageId::checksums).values;
  t += fmt("HLTH sample %s health 0x%08llX | CAN tec %.0f rec %.0f%s%s | missing %.0f unhealthy %.0f dropped %.0f\n",
           h[1] != 0 ? "ok" : "MISSING", static_cast<unsigned long long>(h[0]), h[2], h[3], h[4] != 0 ? " BUS-OFF" : "",
           h[5] != 0 ? " error-passive" : "", f[0], f[1], f[2]);
  t += fmt("SCHD load %.1f %% (max %.1f %%)  overruns: cycle %.0f task %.0f  missed ticks %.0f\n", s[0], s[1], s[2],
           s[3], s[4]);
  t += fmt("BEAT uptime %.0f s  firmware %.0f.%.0f.%.0f  config 0x%06llX  calib 0x%06llX\n", hb[0], hb[1], hb[2], hb[3],
           static_cast<unsigned long long>(ck[0]), static_cast<unsigned long long>(ck[1]));
  t += fmt("%-17s %5s %8s %7s %7s %3s %6s %5s %5s %5s  %s\n", "message", "id", "frames", "rate/Hz", "age/s", "ctr",
           "jumps", "lost", "crc", "gaps", "state");
  for (const telemetry::MessageSpec& spec : telemetry::message_catalog()) {
    const MessageStats& st = m.stats(spec.id);
    const double span_s = static_cast<double>(st.last_rx_us - st.first_rx_us) * 1e-6;
    const double rate = st.frames > 1 && span_s > 0 ? static_cast<double>(st.frames - 1) / span_s : 0.0;
    const char* state = st.frames == 0 ? (spec.period_cycles == 0 ? "-" : "never")
                        : m.stale(spec.id, ctx.now_us) ? "STALE"
                                                       : "ok";
    const double age = st.frames == 0 ? 0.0 : static_cast<double>(ctx.now_us - st.last_rx_us) * 1e-6;
    t += fmt("%-17s 0x%03X %8llu %7.1f %7.2f %3u %6llu %5llu %5llu %5llu  %s\n", spec.name,
             static_cast<unsigned>(spec.can_id), static_cast<unsigned long long>(st.frames), rate, age,
             static_cast<unsigned>(st.last_counter), static_cast<unsigned long long>(st.counter_jumps),
             static_cast<unsigned long long>(st.frames_lost),
             static_cast<unsigned long long>(st.bad_checksums + st.wrong_lengths),
             static_cast<unsigned long long>(st.gaps), state);
  }
  const auto& ev = m.events();
  const std::size_t first = ev.size() > ctx.event_lines ? ev.size() - ctx.event_lines : 0;
  t += fmt("latest events (%zu in all):\n", ev.size());
  for (std::size_t i = first; i < ev.size(); ++i)
    t += fmt("  %.6f %s\n", static_cast<double>(ev[i].t_us) * 1e-6, ev[i].text.c_str());
  return t;
}

}  // namespace hins::sim
