# solver/: scene file -> compiled Model -> dynamics -> run directory. One library per folder
# (or pair of folders), each depending only on those below it:
#   gimbal_solver_cli   run-directory writer and the simulate/check commands   (io/, cli/)
#   gimbal_integrate    time stepping: CVODE, the singular-position bridge, the repartition monitor
#   gimbal_solve        the solves: partitioning and Newton, velocities, accelerations, projection
#   gimbal_assemble     the multibody system: rows and patterns, Φ, Φ_q, inertia, measures, outputs
#   gimbal_spec         the scene loader (YAML -> Model) and model.json
#   gimbal_forces       THE force-kind table, one file per kind, the force set; C++ user elements (user/)
#   gimbal_constraints  primitive constraints and THE joint-kind table
#   gimbal_kinematics   body kinematics, the marker layer, joint measures
#   gimbal_model        expressions, the constant Model, its coordinate layout and State, SceneReader
#   gimbal_linalg       sparse LU (KLU), LDLᵀ, full-pivot elimination   (needs only common/)
#   gimbal_solver       all of the dynamics (an alias of gimbal_integrate, for tests and benches)
#   gimbal_models       force laws and environment models (tables, atmosphere, roads, tires, friction, aero)
#   gimbal_flex         beam finite elements, modal reduction, the floating-frame inertia invariants

add_subdirectory(models)
add_subdirectory(flex)     # flexible bodies: beam FE, modes, floating-frame invariants (gimbal_flex)

add_library(gimbal_model STATIC
  expr/expression.cc
  expr/expr_text.cc
  model/model.cc
  model/coordinates.cc
  model/state.cc
  model/attachment.cc
  spec/scene_reader.cc
  spec/scene_guard.cc
)
target_link_libraries(gimbal_model PUBLIC gimbal_common gimbal_models gimbal_flex nlohmann_json::nlohmann_json yaml-cpp
                      PRIVATE PkgConfig::MUPARSER)
gimbal_set_warnings(gimbal_model)

add_library(gimbal_kinematics STATIC
  kinematics/body_kinematics.cc
  kinematics/joint_measures.cc
  kinematics/point_kinematics.cc
)
target_link_libraries(gimbal_kinematics PUBLIC gimbal_model)
gimbal_set_warnings(gimbal_kinematics)

add_library(gimbal_constraints STATIC
  constraints/primitives.cc
  constraints/joint_kinds.cc
)
target_link_libraries(gimbal_constraints PUBLIC gimbal_kinematics)
gimbal_set_warnings(gimbal_constraints)

add_library(gimbal_forces STATIC
  forces/force_kinds.cc
  forces/force_accumulator.cc
  forces/force_set.cc
  forces/spring_damper.cc
  forces/torsional_spring_damper.cc
  forces/applied_load.cc
  forces/aerodynamic.cc
  forces/joint_friction.cc
  forces/tire_force.cc
  user/registry.cc        # C++ user elements (gimbal_user.h): the `user` kind and its registries
  user/library.cc
  user/user_params.cc
  user/user_setup.cc
  user/user_context.cc
  user/user_kind.cc
)
target_link_libraries(gimbal_forces PUBLIC gimbal_kinematics PRIVATE ${CMAKE_DL_LIBS})
gimbal_set_warnings(gimbal_forces)

add_library(gimbal_spec STATIC
  spec/load_scene.cc
  spec/scene_loader.cc
  spec/scene_bodies.cc
  spec/scene_flexible.cc
  spec/scene_joints.cc
  spec/scene_forces.cc
  spec/initial_measures.cc
  spec/scene_visuals.cc
  spec/scene_render.cc
  spec/scene_tables.cc
  spec/scene_roads.cc
  io/model_json.cc
  io/road_json.cc
)
target_link_libraries(gimbal_spec PUBLIC gimbal_constraints gimbal_forces)
gimbal_set_warnings(gimbal_spec)

# --- sparse linear algebra ---
add_library(gimbal_linalg STATIC
  linalg/klu_solver.cc
  linalg/fixed_pivot_lu.cc
  linalg/permuted_pattern.cc
  linalg/sparse_ldlt.cc
  linalg/pivoted_elimination.cc
)
target_link_libraries(gimbal_linalg PUBLIC gimbal_common PRIVATE gimbal_suitesparse)
gimbal_set_warnings(gimbal_linalg)

# --- the constraint equations and the system they make ---
add_library(gimbal_assemble STATIC
  assemble/row_layout.cc
  assemble/constraint_equations.cc
  assemble/inertia.cc
  assemble/flexible_inertia.cc
  assemble/system_measures.cc
  assemble/outputs.cc
  assemble/system.cc
)
target_link_libraries(gimbal_assemble PUBLIC gimbal_spec)
gimbal_set_warnings(gimbal_assemble)

# --- the solves ---
add_library(gimbal_solve STATIC
  solve/partition.cc
  solve/acceleration.cc
  solve/projector.cc
  solve/initial_assembly.cc
)
target_link_libraries(gimbal_solve PUBLIC gimbal_assemble gimbal_linalg)
gimbal_set_warnings(gimbal_solve)

# --- time stepping ---
add_library(gimbal_integrate STATIC
  integrate/integration.cc
  integrate/cvode_adapter.cc
  integrate/repartition_monitor.cc
  integrate/singular_bridge.cc
  integrate/simulate.cc
)
target_link_libraries(gimbal_integrate PUBLIC gimbal_solve PRIVATE gimbal_sundials)
gimbal_set_warnings(gimbal_integrate)

add_library(gimbal_solver INTERFACE)
target_link_libraries(gimbal_solver INTERFACE gimbal_integrate)

# --- the solver stage's run directory writer and its CLI commands ---
add_library(gimbal_solver_cli STATIC
  io/run_writer.cc
  io/run_directory.cc
  cli/simulate_command.cc
  cli/flexible_report.cc
)
target_link_libraries(gimbal_solver_cli PUBLIC gimbal_solver CLI11::CLI11)
gimbal_set_warnings(gimbal_solver_cli)
