/* The high-level commander as apps call it (crtp_commander_high_level.h). Heights and
 * positions in m, durations in s, yaw in rad; functions answer 0 or an errno code. */
#ifndef CRTP_COMMANDER_HIGH_LEVEL_H_
#define CRTP_COMMANDER_HIGH_LEVEL_H_

#include <stdbool.h>
#include <stdint.h>

#include "math3d.h"
#include "planner.h"
#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

#define NUM_TRAJECTORY_DEFINITIONS 31

typedef enum {
  CRTP_CHL_TRAJECTORY_TYPE_POLY4D = 0,
  CRTP_CHL_TRAJECTORY_TYPE_POLY4D_COMPRESSED = 1,
} crtpCommanderTrajectoryType_t;

bool crtpCommanderHighLevelIsStopped(void);
int crtpCommanderHighLevelTakeoff(const float absoluteHeight_m, const float duration_s);
int crtpCommanderHighLevelTakeoffWithVelocity(const float height_m, const float velocity_m_s,
                                              bool relative);
int crtpCommanderHighLevelTakeoffYaw(const float absoluteHeight_m, const float duration_s,
                                     const float yaw);
int crtpCommanderHighLevelLand(const float absoluteHeight_m, const float duration_s);
int crtpCommanderHighLevelLandWithVelocity(const float height_m, const float velocity_m_s,
                                           bool relative);
int crtpCommanderHighLevelLandYaw(const float absoluteHeight_m, const float duration_s,
                                  const float yaw);
int crtpCommanderHighLevelStop(void);
int crtpCommanderHighLevelDisable(void);
int crtpCommanderBlock(bool doBlock);
bool crtpCommanderHighLevelIsBlocked(void);
int crtpCommanderHighLevelGoTo(const float x, const float y, const float z, const float yaw,
                               const float duration_s, const bool relative);
int crtpCommanderHighLevelGoTo2(const float x, const float y, const float z, const float yaw,
                                const float duration_s, const bool relative, const bool linear);
int crtpCommanderHighLevelSpiral(const float phi, const float r0, const float rf, const float dz,
                                 const float duration_s, const bool sideways);
bool crtpCommanderHighLevelIsTrajectoryDefined(uint8_t trajectoryId);
int crtpCommanderHighLevelStartTrajectory(const uint8_t trajectoryId, const float timeScale,
                                          const bool relativePosition, const bool relativeYaw,
                                          const bool reversed);
int crtpCommanderHighLevelDefineTrajectory(const uint8_t trajectoryId,
                                           const crtpCommanderTrajectoryType_t type,
                                           const uint32_t offset, const uint8_t nPieces);
uint32_t crtpCommanderHighLevelTrajectoryMemSize(void);
bool crtpCommanderHighLevelWriteTrajectory(const uint32_t offset, const uint32_t length,
                                           const uint8_t *data);
bool crtpCommanderHighLevelReadTrajectory(const uint32_t offset, const uint32_t length,
                                          uint8_t *destination);
bool crtpCommanderHighLevelIsTrajectoryFinished(void);
enum trajectory_state crtpCommanderHighLevelGetPlannerState(void);

CRAZYSIM_EXTERN_C_END

#endif /* CRTP_COMMANDER_HIGH_LEVEL_H_ */
