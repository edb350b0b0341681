cmake_policy(VERSION 3.25)
# Fails unless the installed runtime headers (PREFIX/include/meko, meshgen and raster are not
# installed) are the twelve public headers plus the umbrella meko.hpp, with no internal header.
set(expected asset.hpp body_id.hpp error.hpp event.hpp joint.hpp meko.hpp obstacle.hpp query.hpp render_geometry.hpp
             scene.hpp vec2.hpp world.hpp world_def.hpp)
file(GLOB_RECURSE installed RELATIVE "${PREFIX}/include/meko" "${PREFIX}/include/meko/*")
list(SORT installed)
if(NOT installed STREQUAL expected)
  string(REPLACE ";" " " got "${installed}")
  string(REPLACE ";" " " want "${expected}")
  message(FATAL_ERROR "installed headers under ${PREFIX}/include/meko are: ${got}\nexpected: ${want}")
endif()
# The umbrella includes every other public header.
file(READ "${PREFIX}/include/meko/meko.hpp" umbrella)
foreach(header IN LISTS expected)
  if(NOT header STREQUAL "meko.hpp" AND NOT umbrella MATCHES "#include \"meko/${header}\"")
    message(FATAL_ERROR "meko/meko.hpp does not include meko/${header}")
  endif()
endforeach()
list(LENGTH installed n)
message(STATUS "${n} headers installed: the 12 public ones and meko.hpp")

# Public header = public API. Every type the installed headers declare is on this list, each one a
# type a game passes, gets back or derives from (WorldState: the one pointer World keeps, opaque).
set(allowed_types
  Asset AssetFormat AssetSpring AssetTexture AssetTriangle AttachmentBreak AttachmentDef AttachmentId AttachmentKind
  AttachmentPoint Body BodyDef BodyId BodyModel BodyOutline BodyRenderRange DragDef PinId Plasticity TornSpring
  Box BodyHit ContactEvent ContactModel Error Kind HullShape Integrator ObstacleDef ObstacleId ObstaclePlacement Obstacles ParticleHit PointHit QualityMetrics QueryFilter RayHit RenderGeometry
  RenderGeometryBuilder Scene SceneAttachment SceneBody SceneKinematicObstacle SceneMotion ScenePin SceneSensor Segment SensorEvent ShapeKeeping SleepEvent SpringKind StabilityWarning
  TimeStepping Vec2 World WorldDef WorldState)
foreach(header IN LISTS installed)
  file(READ "${PREFIX}/include/meko/${header}" text)
  string(REGEX MATCHALL "(^|\n)[ \t]*(struct|class|enum class|enum|union)[ \t]+[A-Za-z_0-9]+" declarations "${text}")
  foreach(declaration IN LISTS declarations)
    string(REGEX REPLACE ".*[ \t]([A-Za-z_0-9]+)$" "\\1" type "${declaration}")
    list(FIND allowed_types "${type}" allowed)
    if(allowed LESS 0)
      message(FATAL_ERROR "meko/${header} declares ${type}, which is not on the public API's list "
                          "(tests/package/check_installed_headers.cmake): an internal type in an installed header")
    endif()
  endforeach()
  if(text MATCHES "#include \"[^m\"][^\"]*\"" OR text MATCHES "#include \"meko/internal")
    message(FATAL_ERROR "meko/${header} includes something other than a public meko header: ${CMAKE_MATCH_0}")
  endif()
endforeach()

# World keeps its state behind one pointer: its private section holds that and nothing else, and
# world.hpp stays short enough to read as an API.
file(READ "${PREFIX}/include/meko/world.hpp" world)
string(REGEX MATCHALL "\n" world_newlines "${world}")
list(LENGTH world_newlines world_line_count)
# 340: kinematic obstacles' three calls pushed it past the earlier 320.
if(world_line_count GREATER 340)
  message(FATAL_ERROR "meko/world.hpp has ${world_line_count} lines, more than 340")
endif()
string(FIND "${world}" "\nclass World {" world_start)
string(SUBSTRING "${world}" ${world_start} -1 world_class)
string(FIND "${world_class}" "\n};" world_end)
string(SUBSTRING "${world_class}" 0 ${world_end} world_class)
string(FIND "${world_class}" "private:" private_start)
if(private_start LESS 0)
  message(FATAL_ERROR "meko/world.hpp: class World has no private section (expected the state pointer)")
endif()
string(SUBSTRING "${world_class}" ${private_start} -1 private_part)
string(REGEX REPLACE "//[^\n]*" "" private_part "${private_part}")
string(REGEX REPLACE "[ \t\n]+" " " private_part "${private_part}")
string(STRIP "${private_part}" private_part)
if(NOT private_part STREQUAL "private: std::unique_ptr<WorldState> mState;")
  message(FATAL_ERROR "meko/world.hpp: World's private section must be only its state pointer, found: ${private_part}")
endif()
message(STATUS "public API: ${world_line_count} lines in world.hpp, World holds only its state pointer")
