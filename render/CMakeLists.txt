# Snapshots -> PNG frames, contact sheets and a glTF animation. Reads only sim/core types.
set(render_deps seatsim_core PNG::PNG TinyGLTF::TinyGLTF PkgConfig::CAIRO)  # Cairo: frame text and legends; tinygltf: animation.glb
set(render_defines "")
if(OSMESA_FOUND)
  # Never link libGL before libOSMesa (TOOLCHAIN.md): OSMesa exports every gl* entry point itself.
  list(APPEND render_deps PkgConfig::OSMESA)
  set(render_defines SEATSIM_HAVE_OSMESA=1 GL_GLEXT_PROTOTYPES=1)
endif()
seatsim_module(seatsim_render . DEPS ${render_deps} DEFINES ${render_defines})
