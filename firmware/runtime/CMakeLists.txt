# The bare-metal firmware runtime (docs/firmware.md): one static library
# every app on the modelled board links, with its linker script. An app:
#
#   orgsim_bare_app(my_app.elf my_app.c [more sources])
#
# gets the runtime's start-up, vectors, drivers and system calls, newlib
# (libc, libm) and libgcc, the memory layout of runtime.ld and the include
# paths for <orgsim/runtime.h> and <orgsim/bf537.h>. Extra link options
# (target_link_options) may set the linker-script switches, e.g.
# -Wl,--defsym=__rt_dcache_policy=1 (write-through data cache).
set(ORGSIM_RT_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

add_library(orgsim_runtime STATIC
  src/crt0.S src/vectors.S src/boot.c src/startup.c src/irq.c src/syscalls.c src/tick.c
  src/clocks.c src/cache.c src/uart.c src/gptimer.c src/gpio.c src/rtc.c src/wdog.c src/dma.c
  src/ppi.c src/twi.c src/spi.c src/emac.c src/console.c src/ov7670.c src/accel.c)
target_include_directories(orgsim_runtime PUBLIC ${ORGSIM_RT_DIR}/include
                           ${ORGSIM_SOURCE_DIR}/isa/include)
target_compile_options(orgsim_runtime PRIVATE $<$<COMPILE_LANGUAGE:C>:-O2 -ffunction-sections>)
# boot.c runs before SDRAM works: no loop may turn into a call of memset or
# memcpy (in SDRAM).
set_source_files_properties(src/boot.c PROPERTIES
  COMPILE_OPTIONS "-fno-tree-loop-distribute-patterns;-fno-builtin")

# runtime.ld from runtime.ld.in through the C preprocessor, so that its L1
# regions come from orgsim/bf537.h (-undef: no predefined `bfin` to turn
# OUTPUT_ARCH(bfin) into OUTPUT_ARCH(1)).
set(ORGSIM_RT_LD ${CMAKE_CURRENT_BINARY_DIR}/runtime.ld CACHE INTERNAL "")
add_custom_command(OUTPUT ${ORGSIM_RT_LD}
  COMMAND ${CMAKE_C_COMPILER} -E -P -undef -x c -DORGSIM_BF537_PLAIN_NUMBERS
          -I${ORGSIM_SOURCE_DIR}/isa/include ${ORGSIM_RT_DIR}/runtime.ld.in -o ${ORGSIM_RT_LD}
  DEPENDS ${ORGSIM_RT_DIR}/runtime.ld.in ${ORGSIM_SOURCE_DIR}/isa/include/orgsim/bf537.h
  COMMENT "runtime.ld from runtime.ld.in and orgsim/bf537.h")
add_custom_target(orgsim_runtime_ld DEPENDS ${ORGSIM_RT_LD})

function(orgsim_bare_app target)
  add_executable(${target} ${ARGN})
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:C>:-O2>)
  target_include_directories(${target} PRIVATE ${ORGSIM_RT_DIR}/include
                             ${ORGSIM_SOURCE_DIR}/isa/include)
  # The runtime and newlib in one group: newlib's stdio calls the
  # runtime's system calls (_write, _sbrk...), which call back into libc.
  target_link_options(${target} PRIVATE -nostartfiles -nostdlib -T ${ORGSIM_RT_LD}
                      -Wl,-u,__start -Wl,--gc-sections -Wl,--no-warn-rwx-segments)
  target_link_libraries(${target} PRIVATE -Wl,--start-group orgsim_runtime c m gcc
                        -Wl,--end-group)
  set_target_properties(${target} PROPERTIES LINK_DEPENDS ${ORGSIM_RT_LD})
  add_dependencies(${target} orgsim_runtime_ld)
endfunction()
