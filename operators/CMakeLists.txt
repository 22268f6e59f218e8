# irl_operators: scripted virtual humans.
add_library(irl_operators STATIC
  scripted_operator.cc
  operator_crew.cc
  scripted_mistakes.cc
  handover_watch.cc
  pinch.cc
)
target_link_libraries(irl_operators PUBLIC irl_io irl_sim)
