# continuum_core: C++20 + GLM only (nlohmann-json privately, inside io/*.cpp). No GL, GLFW, glad or ImGui:
# the test `core_includes_no_graphics` enforces it.
file(GLOB CONTINUUM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(continuum_core STATIC ${CONTINUUM_CORE_SOURCES})
target_include_directories(continuum_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(continuum_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json continuum_warnings)
target_compile_definitions(continuum_core PUBLIC GLM_FORCE_XYZW_ONLY)
