# The deployable agent stack: Eigen, tinyxml2 and the standard library only (and libsodium
# for the bundle manifest).
# Layers in dependency order; each may use only the ones above it.
add_subdirectory(core)        # clock, geometry, errors, XML reading, atomic files
add_subdirectory(protocol)    # the value types layers exchange
add_subdirectory(params)      # θ and the team file
add_subdirectory(gate)        # Gate layer
add_subdirectory(transfer)    # Transfer layer
add_subdirectory(predict)     # Predict layer
add_subdirectory(world)       # World Model layer (ARPL, fields)
add_subdirectory(decision)    # Decision layer (tree, ψ, low level)
add_subdirectory(supervisor)  # Exception Handler
add_subdirectory(coach)       # the coach agent: the team's base station, from its players' reports
add_subdirectory(stack)       # the control cycle wiring all of them
add_subdirectory(bundle)      # the exported bundle a robot verifies before it runs (libsodium)
add_subdirectory(robot)       # coulomb-robot: one robot's program (the five layers on the wall clock), or its team's base station
