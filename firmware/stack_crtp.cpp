// A packet off the radio link: counted, then handed to the service of its CRTP port
// (crtp.c's dispatch), as the real firmware's CRTP layer does.
#include "firmware/crtp/link_service.h"
#include "firmware/crtp/mem_service.h"
#include "firmware/crtp/platform_service.h"
#include "firmware/crtp/supervisor_service.h"
#include "firmware/stack.h"

namespace crazysim::fw {

void Stack::receive(const CrtpPacket& packet, bool broadcast) {
  if (packet.size > kCrtpMaxPayload) return;  // cannot come off a real radio
  const std::size_t outbox_before = outbox.size();
  dispatch(packet, broadcast);
  crtp_stats.on_rx(tick_count());
  count_sent(outbox_before);
}

void Stack::dispatch(const CrtpPacket& packet, bool broadcast) {
  const std::uint32_t now_ms = tick_count();
  // radiolink.c counts every packet the nRF hands over, null packets included.
  radio.any_packet = true;
  radio.last_packet_ms = now_ms;
  if (broadcast)
    ++radio.numRxBc;
  else
    ++radio.numRxUc;
  if (packet.is_null()) return;
  switch (static_cast<CrtpPort>(packet.port())) {
    case CrtpPort::Console:
      break;  // the console is downlink only
    case CrtpPort::Param:
      param_service.handle(packet, outbox);
      break;
    case CrtpPort::Setpoint: {
      setpoint_t sp;
      const bool disabled = commander.active_priority() == kCommanderPriorityDisable;
      if (packet.channel() == 0 && rpyt.decode(packet, &sp, disabled)) {
        set_setpoint(sp, kCommanderPriorityCrtp);
      }
      break;
    }
    case CrtpPort::Mem:
      MemService::handle(packet, hlc.memory, outbox);
      break;
    case CrtpPort::Log:
      log_service.handle(packet, outbox);
      break;
    case CrtpPort::Localization:
      localization.handle(packet, now_ms, measurements, supervisor);
      break;
    case CrtpPort::GenericSetpoint:
      if (packet.channel() == 0) {
        setpoint_t sp;
        if (decode_generic_setpoint(packet, &sp)) set_setpoint(sp, kCommanderPriorityCrtp);
      } else if (packet.channel() == 1 && packet.size >= 5 && packet.data[0] == 0) {
        // notifySetpointsStop [0, u32 remainValidMillisecs]: hand back to the planner.
        std::uint32_t remain = 0;
        for (int i = 0; i < 4; ++i)
          remain |= static_cast<std::uint32_t>(packet.data[1 + i]) << (8 * i);
        commander.notify_setpoints_stop(remain, now_ms);
        hlc.tell_state(state);
        hlc.planner.stop();
      }
      break;
    case CrtpPort::HighLevelCommander:
      if (packet.channel() == 0 && packet.size >= 1) {
        const std::uint8_t result = hlc.handle(packet, time_s());
        outbox.push_back(HighLevelCommander::reply(packet, result));
      }
      break;
    case CrtpPort::Supervisor:
      SupervisorService::handle(packet, supervisor, supervisor_bitfield(), now_ms, outbox);
      break;
    case CrtpPort::Platform:
      if (packet.channel() == PlatformService::kAppChannel)
        app_channel.incoming(packet);
      else
        PlatformService::handle(packet, device_name, supervisor, outbox);
      break;
    case CrtpPort::Link:
      LinkService::handle(packet, outbox);
      break;
    default:
      break;  // unknown port: silence
  }
}

}  // namespace crazysim::fw
