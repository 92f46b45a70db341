/* Forced into every firmware source crazysim compiles (after autoconf.h): what the ARM
 * build's compiler gives that the host's lacks. */
#ifndef CRAZYSIM_FW_PRELUDE_H
#define CRAZYSIM_FW_PRELUDE_H

/* -mfp16-format=ieee's half float: the host's IEEE binary16 type (GCC 12 on x86-64). */
#define __fp16 _Float16

/* The Cortex-M hint and barrier instructions that portable code issues as inline assembly
 * (system.c's idle hook sleeps with `wfi`): assembler macros that emit nothing, so the
 * host's assembler accepts them. GCC emits top-level asm before the functions. */
#ifndef __ASSEMBLER__
__asm__(
    ".macro wfi\n.endm\n"
    ".macro wfe\n.endm\n"
    ".macro sev\n.endm\n"
    ".macro isb opt=\n.endm\n"
    ".macro dsb opt=\n.endm\n"
    ".macro dmb opt=\n.endm\n");
#endif

#endif /* CRAZYSIM_FW_PRELUDE_H */
