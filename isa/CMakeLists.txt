# The Blackfin instruction-set simulator: no SystemC in here.
add_library(orgsim_isa STATIC
  src/decode.cc
  src/memory.cc
  src/cpu.cc
  src/semantics_table.cc
  src/sem_control.cc
  src/sem_alu16.cc
  src/sem_loadstore.cc
  src/sem_dsp_alu.cc
  src/sem_dsp_mac.cc
  src/sem_dsp_shift.cc
)
target_include_directories(orgsim_isa PUBLIC include)
target_compile_options(orgsim_isa PRIVATE -O2)
