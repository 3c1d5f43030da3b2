# Host tests. ISA tests assemble snippets with the bfin-elf toolchain.
add_library(orgsim_asm_harness STATIC isa/asm_harness.cc)
target_link_libraries(orgsim_asm_harness PUBLIC orgsim_isa)
target_compile_definitions(orgsim_asm_harness PUBLIC ORGSIM_TOOLCHAIN_DIR="${ORGSIM_TOOLCHAIN_DIR}")
target_include_directories(orgsim_asm_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Every tests/isa/test_*.cc is one GoogleTest executable.
file(GLOB ORGSIM_ISA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/isa/test_*.cc)
foreach(src ${ORGSIM_ISA_TESTS})
  get_filename_component(name ${src} NAME_WE)
  orgsim_gtest(isa_${name} SOURCES ${src} LIBS orgsim_asm_harness)
endforeach()
