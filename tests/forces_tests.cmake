# Force elements in scenes (solver/forces/): strings, aerodynamics, joint friction, tires on roads,
# against closed forms (each file's header says what it compares and with which tolerance).
gimbal_add_test(string_test SOURCES validation/forces/string_test.cc LIBS gimbal_solver LABELS validation)
gimbal_add_test(aerodynamic_test SOURCES validation/forces/aerodynamic_test.cc LIBS gimbal_solver LABELS validation)
gimbal_add_test(joint_friction_test SOURCES validation/forces/joint_friction_test.cc LIBS gimbal_solver LABELS validation)
gimbal_add_test(tire_element_test SOURCES validation/forces/tire_element_test.cc LIBS gimbal_solver LABELS validation)
