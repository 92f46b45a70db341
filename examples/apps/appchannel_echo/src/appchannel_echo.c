/* crazysim example app: the app channel, as the firmware's app_appchannel_test. It waits
 * for packets of three floats from the ground and answers their sum. cflib:
 *   cf.appchannel.send_packet(struct.pack("<fff", 1, 2, 3))  -> a packet "<f" = 6 */
#include <stdint.h>

#include "app.h"
#include "app_channel.h"
#include "log.h"

#define DEBUG_MODULE "APPCHAN"
#include "debug.h"

struct testPacketRX {
  float x;
  float y;
  float z;
} __attribute__((packed));

struct testPacketTX {
  float sum;
} __attribute__((packed));

static uint32_t received = 0;

void appMain() {
  DEBUG_PRINT("Waiting for packets ...\n");
  struct testPacketRX rx;
  struct testPacketTX tx;
  while (1) {
    if (appchannelReceiveDataPacket(&rx, sizeof(rx), APPCHANNEL_WAIT_FOREVER)) {
      received++;
      tx.sum = rx.x + rx.y + rx.z;
      appchannelSendDataPacketBlock(&tx, sizeof(tx));
    }
  }
}

LOG_GROUP_START(appchan)
LOG_ADD(LOG_UINT32, received, &received)
LOG_GROUP_STOP(appchan)
