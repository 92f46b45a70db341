/* crazysim's C SDK: the real Crazyflie firmware's app and out-of-tree interfaces, written
 * anew for simulated drones. This file holds what every SDK header needs. */
#ifndef CRAZYSIM_SDK_H_
#define CRAZYSIM_SDK_H_

/* The Crazyflie's compiler (arm-none-eabi-gcc) stores an enum in the smallest integer that
 * holds its values; on the host an enum is an int. The enums that are fields of shared
 * structs are therefore declared one byte wide, as the firmware sees them. */
#ifdef __cplusplus
#define CRAZYSIM_ENUM_U8(tag) enum tag : unsigned char
#define CRAZYSIM_EXTERN_C_BEGIN extern "C" {
#define CRAZYSIM_EXTERN_C_END }
#else
#define CRAZYSIM_ENUM_U8(tag) enum __attribute__((packed)) tag
#define CRAZYSIM_EXTERN_C_BEGIN
#define CRAZYSIM_EXTERN_C_END
#endif

/* Version of this SDK's binary interface (checked when an app is loaded). */
#define CRAZYSIM_SDK_ABI_VERSION 1

/* Pulls the app's generated Kconfig values in when they exist (apps built by crazysim). */
#if defined(__has_include)
#if __has_include("autoconf.h")
#include "autoconf.h"
#endif
#endif

#endif /* CRAZYSIM_SDK_H_ */
