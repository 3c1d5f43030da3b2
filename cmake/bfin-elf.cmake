# CMake toolchain file for the bfin-elf cross compiler built by tools/bootstrap.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR bfin)

if(NOT ORGSIM_TOOLCHAIN_DIR)
  if(DEFINED ENV{ORGSIM_CACHE})
    set(ORGSIM_TOOLCHAIN_DIR "$ENV{ORGSIM_CACHE}/toolchain")
  else()
    set(ORGSIM_TOOLCHAIN_DIR "$ENV{HOME}/.cache/orgsim/toolchain")
  endif()
endif()
set(ORGSIM_TOOLCHAIN_DIR "${ORGSIM_TOOLCHAIN_DIR}" CACHE PATH "bfin-elf toolchain prefix")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES ORGSIM_TOOLCHAIN_DIR)

set(CMAKE_C_COMPILER "${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-gcc")
set(CMAKE_ASM_COMPILER "${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-gcc")
set(CMAKE_AR "${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-ar" CACHE FILEPATH "")
set(CMAKE_RANLIB "${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-ranlib" CACHE FILEPATH "")
set(CMAKE_OBJDUMP "${ORGSIM_TOOLCHAIN_DIR}/bin/bfin-elf-objdump" CACHE FILEPATH "")
set(CMAKE_C_FLAGS_INIT "-mcpu=bf537")
# Executables link against newlib's simulator support (libsim) by default;
# firmware targets that run on the modelled board override this.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-msim")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH "${ORGSIM_TOOLCHAIN_DIR}/bfin-elf")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
