# Dynamics: math, constraint primitives and joint kinds, assembly, partitioning, integration.
gimbal_add_test(euler_params_test SOURCES unit/solver/math/euler_params_test.cc LIBS gimbal_core LABELS unit)
gimbal_add_test(primitives_test SOURCES unit/solver/constraints/primitives_test.cc LIBS gimbal_solver LABELS unit)
gimbal_add_test(rigid_body_test SOURCES validation/analytic/rigid_body_test.cc LIBS gimbal_solver LABELS validation)
gimbal_add_test(joint_kinds_test SOURCES unit/solver/constraints/joint_kinds_test.cc LIBS gimbal_solver LABELS unit)
gimbal_add_test(forces_test SOURCES unit/solver/assemble/forces_test.cc LIBS gimbal_solver LABELS unit)
gimbal_add_test(simulate_command_test SOURCES unit/solver/cli/simulate_command_test.cc LIBS gimbal_solver_cli LABELS unit)
gimbal_add_test(ode_coupling_test SOURCES validation/analytic/ode_coupling_test.cc LIBS gimbal_solver LABELS validation)
gimbal_add_test(singular_positions_test SOURCES validation/mechanisms/singular_positions_test.cc LIBS gimbal_solver LABELS validation)
