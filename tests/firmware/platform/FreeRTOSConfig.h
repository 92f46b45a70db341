/* What a checkout's FreeRTOSConfig.h gives the platform layer, for its stand-alone test
 * (platform_test.c): a 1 kHz tick and a small heap. */
#ifndef FREERTOS_CONFIG_H
#define FREERTOS_CONFIG_H
#define configTICK_RATE_HZ ((TickType_t)1000)
#define configMINIMAL_STACK_SIZE ((unsigned short)150)
#define configTOTAL_HEAP_SIZE ((size_t)4096)
#define configASSERT(x) ((void)0)
#define M2T(X) ((unsigned int)(X))
#define configMAX_PRIORITIES (6)
#define configMAX_TASK_NAME_LEN (10)
#define configTIMER_TASK_PRIORITY 1
#define configTIMER_QUEUE_LENGTH 20
#define configTIMER_TASK_STACK_DEPTH (configMINIMAL_STACK_SIZE * 4)
#endif
