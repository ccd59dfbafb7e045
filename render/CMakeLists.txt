# The offscreen renderer, in three parts:
#   hopperlab_render        the module (.so) with all GL, FreeType and libpng
#                           code; loaded with dlopen() only when a figure is
#                           asked for, never linked by the program;
#   hopperlab_render_loader the static library the program links: finds and
#                           loads the module (libdl only, no GL header);
#   hopperlab_render_ticks  round-number axis ticks, pure arithmetic, linked
#                           into the module and straight into the tests.

find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY NAMES OSMesa OSMesa16 REQUIRED)

if(NOT DEFINED HOPPERLAB_ASSETS_DIR)
  set(HOPPERLAB_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../assets")
endif()

# Installed, the module goes to lib/hopperlab and the assets to
# share/hopperlab/assets. The program finds them relative to itself (and the
# module its assets relative to itself), so the installed tree runs from any
# prefix `cmake --install --prefix` chooses, and moved as a whole.
include(GNUInstallDirs)
set(HOPPERLAB_MODULE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/hopperlab")
set(HOPPERLAB_ASSETS_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/hopperlab/assets")
file(RELATIVE_PATH HOPPERLAB_MODULE_FROM_PROGRAM "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${HOPPERLAB_MODULE_INSTALL_DIR}")
file(RELATIVE_PATH HOPPERLAB_ASSETS_FROM_MODULE "${CMAKE_INSTALL_PREFIX}/${HOPPERLAB_MODULE_INSTALL_DIR}"
     "${CMAKE_INSTALL_PREFIX}/${HOPPERLAB_ASSETS_INSTALL_DIR}")

add_library(hopperlab_render_ticks STATIC Ticks.cpp)
target_include_directories(hopperlab_render_ticks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Hidden so that the module, which links it, still exports only its entry point.
set_target_properties(hopperlab_render_ticks PROPERTIES CXX_VISIBILITY_PRESET hidden)

add_library(hopperlab_render MODULE
  Assets.cpp
  Canvas.cpp
  ColorBar.cpp
  ColorMap.cpp
  Font.cpp
  GLContext.cpp
  GlyphAtlas.cpp
  ModuleEntry.cpp
  PlotLegend.cpp
  PlotRenderer.cpp
  Png.cpp
  ScanlineDeflate.cpp
  Renderer.cpp
  ShapeShader.cpp
  SnapshotRenderer.cpp
)
target_include_directories(hopperlab_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OSMESA_INCLUDE_DIR})
target_compile_definitions(hopperlab_render PRIVATE HOPPERLAB_ASSETS_DIR="${HOPPERLAB_ASSETS_DIR}"
                           HOPPERLAB_ASSETS_FROM_MODULE="${HOPPERLAB_ASSETS_FROM_MODULE}")
target_link_libraries(hopperlab_render PRIVATE hopperlab_render_ticks ${OSMESA_LIBRARY} Freetype::Freetype PNG::PNG ZLIB::ZLIB
                      ${CMAKE_DL_LIBS})
# Next to the hopperlab executable, where the loader looks first. Only the
# entry point is exported; --no-undefined catches a missing library at link
# time instead of at the first figure.
set_target_properties(hopperlab_render PROPERTIES
  PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/experiments"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(hopperlab_render PRIVATE "LINKER:--no-undefined")

add_library(hopperlab_render_loader STATIC RenderModule.cpp)
target_include_directories(hopperlab_render_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(hopperlab_render_loader PRIVATE
  HOPPERLAB_RENDER_MODULE_NAME="$<TARGET_FILE_NAME:hopperlab_render>"
  HOPPERLAB_MODULE_FROM_PROGRAM="${HOPPERLAB_MODULE_FROM_PROGRAM}"
  HOPPERLAB_RENDER_MODULE_BUILD_PATH="$<TARGET_FILE:hopperlab_render>")
target_link_libraries(hopperlab_render_loader PUBLIC ${CMAKE_DL_LIBS})
# Building anything that can load the module builds the module too.
add_dependencies(hopperlab_render_loader hopperlab_render)

install(TARGETS hopperlab_render LIBRARY DESTINATION ${HOPPERLAB_MODULE_INSTALL_DIR})
install(DIRECTORY ${HOPPERLAB_ASSETS_DIR}/fonts ${HOPPERLAB_ASSETS_DIR}/colormaps
        DESTINATION ${HOPPERLAB_ASSETS_INSTALL_DIR})
