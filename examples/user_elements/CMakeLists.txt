# The example library of user elements (docs/user_elements.md): a MODULE library, loaded by the
# scenes that name it (library: libgimbal_example_elements.so). It needs only the user-element
# header solver/user/gimbal_user.h, not Gimbal's libraries.
add_library(gimbal_example_elements MODULE example_elements.cc)
target_include_directories(gimbal_example_elements PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(gimbal_example_elements PROPERTIES CXX_VISIBILITY_PRESET hidden)
gimbal_set_warnings(gimbal_example_elements)
