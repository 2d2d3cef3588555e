# Analyses of the assembled system: the time-domain run (Simulation), static equilibrium, steady
# operating point, linear model, modes, frequency response, screening, stability, power curve, and
# the model stages before a build (slender-body drift).
file(GLOB FOWT_ANALYSIS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fowt_analysis STATIC ${FOWT_ANALYSIS_SRC})
target_link_libraries(fowt_analysis PUBLIC fowt_coupling)
