# cs::study: the user study of the paper (docs/study.md) without a window: its config, the
# participants' trial plans, the results files, the protocol, and the analysis.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(cs_study
  study_config.cpp
  trial_plan.cpp
  results_log.cpp
  trackball.cpp
  study_session.cpp
  event_script.cpp
  anova.cpp
  study_analysis.cpp)
add_library(cs::study ALIAS cs_study)
target_include_directories(cs_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cs_study PUBLIC cs::core cs::geom cs::io PRIVATE nlohmann_json::nlohmann_json Boost::headers Eigen3::Eigen)
cs_set_warnings(cs_study)
