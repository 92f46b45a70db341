/* The real firmware's linker script (tools/make/F405/linker/sections_FLASH.ld) gathers the
 * tables that PARAM_GROUP_START, LOG_GROUP_START, DECK_DRIVER, the deck backends and
 * EVENTTRIGGER place in named sections (".param.<group>", ...) between start and stop
 * symbols, in link order. Section names with a dot get no __start_/__stop_ symbols from
 * the host linker, so this fragment (added to the default script with INSERT) does the
 * same on the host, for the per-checkout module crazysim links. Written for crazysim.
 * The firmware walks each table as one array (param_logic.c, log.c, deck_drivers.c), so
 * the groups must follow each other without padding: on the ARM they do (4-byte
 * alignment), but GCC aligns an x86-64 array of 32 bytes or more to 32, which would leave
 * holes between groups (struct param_s is 40 bytes). SUBALIGN(8) places every group at
 * its type's own alignment (8: the pointers). Nothing refers to a group's array by name,
 * so no code relies on the larger alignment. */
SECTIONS
{
  .crazysim_param : ALIGN(8) SUBALIGN(8) { _param_start = .; KEEP(*(.param)) KEEP(*(.param.*)) _param_stop = .; }
  .crazysim_log : ALIGN(8) SUBALIGN(8) { _log_start = .; KEEP(*(.log)) KEEP(*(.log.*)) _log_stop = .; }
  .crazysim_deckDriver : ALIGN(8) SUBALIGN(8) { _deckDriver_start = .; KEEP(*(.deckDriver)) KEEP(*(.deckDriver.*)) _deckDriver_stop = .; }
  .crazysim_deckBackend : ALIGN(8) SUBALIGN(8) { _deckBackend_start = .; KEEP(*(.deckBackend)) KEEP(*(.deckBackend.*)) _deckBackend_stop = .; }
  .crazysim_eventtrigger : ALIGN(8) SUBALIGN(8) { _eventtrigger_start = .; KEEP(*(.eventtrigger)) KEEP(*(.eventtrigger.*)) _eventtrigger_stop = .; }
}
INSERT AFTER .data;

/* param_logic.c finds a param's default value through the start of .text and .data and
 * the flash image of .data (_stext, _sdata, _edata, _sidata): a variable between _sdata
 * and _edata has its initial value at the same offset from _sidata. On the ARM the image
 * is in flash and the startup code copies it to RAM; on the host the loader maps .data
 * with its initial values, so the image is room after .bss that crazysim fills with a
 * copy of [_sdata, _edata) as it loads the module, before anything runs
 * (runtime/fwbuild/firmware_module.cpp). */
_stext = ADDR(.text);
_sdata = ADDR(.data);
SECTIONS
{
  .crazysim_sidata (NOLOAD) : ALIGN(32) { _sidata = .; . = . + (ABSOLUTE(_edata) - ABSOLUTE(_sdata)); }
}
INSERT AFTER .bss;
