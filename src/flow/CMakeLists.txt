# cs::flow: vector fields (analytic, gridded), field-line integration (RK4, RK45) and seeding.
add_library(cs_flow
  analytic_fields.cpp
  integrate.cpp
  seeding.cpp
  even_seeding.cpp
  time_series.cpp
  surface_flow.cpp)
add_library(cs::flow ALIAS cs_flow)
target_include_directories(cs_flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_flow PUBLIC cs::geom PRIVATE TBB::tbb)
cs_set_warnings(cs_flow)
