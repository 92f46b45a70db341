/* The app channel (app_channel.h): packets of up to 30 bytes between an app and the
 * ground over CRTP port 13, channel 2 (cflib's `Crazyflie.appchannel`). */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "crtp.h"

CRAZYSIM_EXTERN_C_BEGIN

#define APPCHANNEL_WAIT_FOREVER (-1)
#define APPCHANNEL_MTU (30)

/* Deprecated in the firmware: the blocking send. */
void appchannelSendPacket(void *data, size_t length);
/* Sends up to 30 bytes; waits for room in the link's queue. */
void appchannelSendDataPacketBlock(void *data, size_t length);
/* Sends up to 30 bytes; 1 when queued, 0 when the link's queue was full. */
int appchannelSendDataPacket(void *data, size_t length);
/* Deprecated in the firmware: appchannelReceiveDataPacket. */
size_t appchannelReceivePacket(void *buffer, size_t max_length, int timeout_ms);
/* Waits up to `timeout_ms` (APPCHANNEL_WAIT_FOREVER: no limit) for a packet; answers the
 * bytes copied, 0 on timeout. */
size_t appchannelReceiveDataPacket(void *buffer, size_t max_length, int timeout_ms);
/* True once if packets were dropped because the app's 10-packet queue was full. */
bool appchannelHasOverflowOccurred(void);
bool appchannelHasOverflowOccured(void);

CRAZYSIM_EXTERN_C_END
