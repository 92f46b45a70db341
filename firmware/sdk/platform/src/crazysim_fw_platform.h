/* The simulation platform layer's own sources (firmware/sdk/platform/src): compiled by
 * `crazysim firmware build` with a checkout's flags and linked with its objects into the
 * per-checkout module (firmware.so). Everything here is written for crazysim. */
#ifndef CRAZYSIM_FW_PLATFORM_H
#define CRAZYSIM_FW_PLATFORM_H

/* A placeholder's body: prints "crazysim platform: <what> is not simulated yet" on stderr
 * and aborts. Used for every function the link needs whose simulation does not exist yet,
 * so that nothing silently does nothing. */
__attribute__((noreturn)) void crazysim_fw_not_simulated(const char *what);

/* Defines NAME as a function that never returns. Its C signature is irrelevant to the
 * callers (the firmware's headers declare the real one; the call aborts before anything is
 * returned), so placeholders are written without the drivers' types. */
#define CRAZYSIM_FW_PLACEHOLDER(NAME) \
  void NAME(void);                    \
  void NAME(void) { crazysim_fw_not_simulated(#NAME); }

#endif /* CRAZYSIM_FW_PLATFORM_H */
