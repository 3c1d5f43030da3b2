# The organism library (docs/firmware.md "Organism protocol"). Built twice,
# as vision/ is: for the host (orgsim_organism_proto only: the protocol
# engine and the command-line keys, pure C, for tests/firmware's unit
# tests) and, through cmake/bfin-project, for bfin-elf, where
# orgsim_organism adds the EMAC/timer glue every module role links.
add_library(orgsim_organism_proto STATIC src/proto.c src/args.c)
target_include_directories(orgsim_organism_proto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(orgsim_organism_proto PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF)
target_compile_options(orgsim_organism_proto PRIVATE -O2)

if(CMAKE_CROSSCOMPILING)
  # newlib again after the engine (snprintf, memcpy): the app's runtime link
  # group comes before it on the command line.
  target_link_libraries(orgsim_organism_proto PUBLIC c gcc)
  add_library(orgsim_organism STATIC src/node.c)
  target_link_libraries(orgsim_organism PUBLIC orgsim_organism_proto orgsim_runtime)
  target_compile_options(orgsim_organism PRIVATE -O2)
endif()
