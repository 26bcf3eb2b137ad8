find_package(SUNDIALS REQUIRED)

add_library(ringtwist_ringgas
  piston_kinematics.cpp orifice_flow.cpp pressure_trace.cpp area_interpolation.cpp
  ring_face_loads.cpp ring_dynamics.cpp ode_integrator.cpp fast_serial_vector.cpp gas_network.cpp
  engine_case.cpp
  pack_model.cpp cycle_solver.cpp chamber_model.cpp
  lubrication/face_profile.cpp lubrication/oil_viscosity.cpp lubrication/liner_temperature.cpp
  lubrication/asperity_contact.cpp lubrication/reynolds_film.cpp lubrication/ring_film.cpp
  lubrication/film_cycle.cpp lubrication/film_grid.cpp
  lubrication/film_track.cpp)
add_library(ringtwist::ringgas ALIAS ringtwist_ringgas)
target_include_directories(ringtwist_ringgas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_ringgas PUBLIC ringtwist::common ringtwist::mesh PRIVATE SUNDIALS::cvode_shared ringtwist::options)
