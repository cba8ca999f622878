# ece::app — the application layer, compiled once: solving a problem file with a named planner,
# executing plans and policies, plan/policy JSON. The planners of the bundled robots are
# explicitly instantiated here: the solvers one generated source per robot × variant so that
# they build in parallel (app/solver_instances.hpp), their compositions (solveVariant, JSON,
# execution) one per robot (app/instances.hpp); those headers declare them `extern template`
# for every other translation unit.

# ece::core — the non-template code of geometry, scene, io and workspace, compiled once. Linking
# it sets ECE_COMPILED_LIBRARY, so the headers only declare those functions (core/config.hpp).
add_library(ece_core STATIC core/geometry.cpp core/scene.cpp core/io.cpp core/workspace.cpp core/sequencing.cpp core/granular.cpp
                            core/io/urdf_robot.cpp core/io/urdf_bodies.cpp)
add_library(ece::core ALIAS ece_core)
# urdfdom is private (no public header names it); a static library still hands it to whoever
# links ece::core, so the installed config finds it too (cmake/eceConfig.cmake.in).
target_link_libraries(ece_core PUBLIC ece PRIVATE urdfdom::urdfdom_model $<BUILD_INTERFACE:ece_warnings>)
target_compile_definitions(ece_core PUBLIC ECE_COMPILED_LIBRARY)
set_target_properties(ece_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

# <name>=<robot type>
set(ECE_APP_ROBOTS
    "gripper=::ece::robot::PlanarGripper"
    "wam=::ece::robot::BarrettWam")
# <name>=<variant tag>,<solver>,<expand>,<partition>
set(ECE_APP_VARIANTS
    "cerrt=CerrtVariant,ConformantSolver,RandomExpand,NoPartition"
    "cet=CetVariant,ConformantSolver,CetExpand,NoPartition"
    "ceet=CeetVariant,ConformantSolver,CeetExpand,NoPartition"
    "concerrt=ConCerrtVariant,ContingentSolver,RandomExpand,ContactPartition"
    "concerrt_strict=ConCerrtStrictVariant,ContingentSolver,RandomExpand,StrictContactPartition"
    "concet=ConCetVariant,ContingentSolver,CetExpand,ContactPartition"
    "conceet=ConCeetVariant,ContingentSolver,CeetExpand,ContactPartition"
    # the Π-guided planners (docs/guided.md): their Expand is in ece::sequencing (5th field)
    "cesrt=CesrtVariant,ConformantSolver,SequenceExpand,NoPartition,sequencing"
    "concesrt=ConCesrtVariant,ContingentSolver,SequenceExpand,ContactPartition,sequencing")

set(_ece_app_generated)
foreach(_robot_entry IN LISTS ECE_APP_ROBOTS)
  string(REPLACE "=" ";" _r "${_robot_entry}")
  list(GET _r 0 _robot_name)
  list(GET _r 1 ROBOT)
  set(_file "${CMAKE_CURRENT_BINARY_DIR}/app/${_robot_name}_belief_space.cpp")
  configure_file(app/belief_space.cpp.in "${_file}" @ONLY)
  list(APPEND _ece_app_generated "${_file}")
  set(_file "${CMAKE_CURRENT_BINARY_DIR}/app/${_robot_name}_planners.cpp")
  configure_file(app/planners.cpp.in "${_file}" @ONLY)
  list(APPEND _ece_app_generated "${_file}")
  foreach(_variant_entry IN LISTS ECE_APP_VARIANTS)
    string(REPLACE "=" ";" _v "${_variant_entry}")
    list(GET _v 0 _variant_name)
    list(GET _v 1 _fields)
    string(REPLACE "," ";" _fields "${_fields}")
    list(GET _fields 0 VARIANT)
    list(GET _fields 1 SOLVER)
    list(GET _fields 2 EXPAND)
    list(GET _fields 3 PARTITION)
    set(EXPAND_NS planning)
    list(LENGTH _fields _nfields)
    if(_nfields GREATER 4)
      list(GET _fields 4 EXPAND_NS)
    endif()
    set(_file "${CMAKE_CURRENT_BINARY_DIR}/app/${_robot_name}_${_variant_name}_solver.cpp")
    configure_file(app/solver.cpp.in "${_file}" @ONLY)
    list(APPEND _ece_app_generated "${_file}")
  endforeach()
endforeach()

add_library(ece_app STATIC app/solve_problem.cpp app/execute_problem.cpp app/verified_solve.cpp app/contingent_fallback.cpp app/sequence_problem.cpp app/campaign_spec.cpp
                           app/shifted_problem.cpp app/campaign_run.cpp app/campaign_report.cpp app/campaign_ompl_log.cpp
                           app/campaign_checkpoints.cpp app/campaign_pile_report.cpp
                           ${_ece_app_generated})
add_library(ece::app ALIAS ece_app)
target_link_libraries(ece_app PUBLIC ece_core PRIVATE $<BUILD_INTERFACE:ece_warnings>)
# Campaign results record the build they came from: the commit at configure time ("-dirty" when
# the tree had changes then; re-run cmake after committing for an exact id). A generated header,
# not a compile definition: configure_file rewrites it only when the id changes, and only
# campaign_run.cpp includes it (a definition would sit in the target's flags, and every unit of
# ece_app would rebuild at each commit).
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE ECE_BUILD_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _ece_git)
if(NOT _ece_git EQUAL 0 OR ECE_BUILD_COMMIT STREQUAL "")
  set(ECE_BUILD_COMMIT "unknown")
endif()
configure_file(app/build_info.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/app/ece_build_info.hpp" @ONLY)
target_include_directories(ece_app PRIVATE $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/app>)
set_target_properties(ece_app PROPERTIES EXPORT_NAME app POSITION_INDEPENDENT_CODE ON)

# ece::viz — the compiled part of the drawing layer: charts, a campaign report's figures and the
# policy drawing (viz/chart.hpp, viz/campaign_plots.hpp, viz/draw_policy.hpp). Linking it sets
# ECE_COMPILED_VIZ, so draw_policy.hpp only declares drawPolicy. The scene and tree drawings stay
# header-only.
add_library(ece_viz STATIC viz/chart.cpp viz/campaign_plots.cpp viz/campaign_pile_plots.cpp
                           viz/draw_policy.cpp)
add_library(ece::viz ALIAS ece_viz)
target_link_libraries(ece_viz PUBLIC ece_app PRIVATE $<BUILD_INTERFACE:ece_warnings>)
target_compile_definitions(ece_viz PUBLIC ECE_COMPILED_VIZ)
set_target_properties(ece_viz PROPERTIES EXPORT_NAME viz POSITION_INDEPENDENT_CODE ON)
