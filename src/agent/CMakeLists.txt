# The player agent.
#   agent_core: the decision (base strategy), timing, options, debug log; needs no world model, so
#               its tests run on hand-built situations.
#   agent:      connection, world-model adapter, skills execution, the sense-think-act loop.
#   player:     the executable (build/bin/player).
add_library(agent_core
  action_timing.cpp
  debug_log.cpp
  decision.cpp
  demeer5.cpp
  intent.cpp
  kick_commitment.cpp
  pass_selector.cpp
  player_options.cpp
  set_play.cpp
)
target_include_directories(agent_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(agent_core PUBLIC formations common Boost::headers Boost::program_options
                                 PRIVATE passgrad_warnings)
if(TARGET learning)
  target_link_libraries(agent_core PUBLIC learning)
endif()

add_library(agent
  action_executor.cpp
  learned_pass_selector.cpp
  player_agent.cpp
  server_connection.cpp
  situation_builder.cpp
)
target_include_directories(agent PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(agent PUBLIC agent_core Threads::Threads PRIVATE passgrad_warnings)
# The modules the agent builds on; linked as soon as their targets exist.
set(PASSGRAD_AGENT_COMPLETE TRUE)
foreach(dep IN ITEMS worldmodel skills learning)
  if(TARGET ${dep})
    target_link_libraries(agent PUBLIC ${dep})
  else()
    set(PASSGRAD_AGENT_COMPLETE FALSE)
  endif()
endforeach()
set(PASSGRAD_AGENT_COMPLETE ${PASSGRAD_AGENT_COMPLETE} PARENT_SCOPE)

if(PASSGRAD_AGENT_COMPLETE)
  add_executable(player main.cpp)
  target_link_libraries(player PRIVATE agent passgrad_warnings)
  set_target_properties(player PROPERTIES PASSGRAD_LTO_PROGRAM ON)  # link-time optimised (CMakeLists.txt)
else()
  message(STATUS "agent: worldmodel/skills/learning not all built yet; build/bin/player is skipped")
endif()
