# The Blackfin instruction-set simulator: no SystemC in here.
add_library(orgsim_isa STATIC
  src/decode.cc
  src/disasm.cc
  src/memory.cc
  src/cpu.cc
  src/elf.cc
  src/syscalls.cc
  src/semantics_table.cc
  src/fast_forms.cc
  src/sem_control.cc
  src/sem_alu16.cc
  src/sem_loadstore.cc
  src/sem_dsp_alu.cc
  src/sem_dsp_mac.cc
  src/sem_dsp_shift.cc
  src/cache.cc
  src/ext_memory.cc
  src/timing_rules.cc
  src/timing.cc
  src/report.cc
  src/register_bank.cc
  src/core_mmrs.cc
)
target_include_directories(orgsim_isa PUBLIC include)
target_compile_options(orgsim_isa PRIVATE -O2)

# Standalone runner for Blackfin ELF programs (like the GNU sim's bfin-elf-run).
add_executable(orgsim-run run/orgsim_run.cc)
target_link_libraries(orgsim-run PRIVATE orgsim_isa)
