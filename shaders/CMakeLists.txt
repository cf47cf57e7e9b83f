file(GLOB CURTAIN_KERNELS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
if(CURTAIN_KERNELS)
  curtain_add_shaders(curtain_shaders ${CURTAIN_KERNELS})
endif()
