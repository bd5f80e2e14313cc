# What the programs share, one library per folder, each with its own include root
# (libs/<lib>/include, spelled "intent/<lib>/x.h"). A library sees only the headers of the
# libraries it links, so an include of a higher layer is a build error here; server/'s own
# folders are checked by tests/layers (docs/architecture.md lists the layers).
#
#   observability  log, counters, histograms            (leaf: everyone may use it)
#   json           checks of untrusted JSON              (leaf: everyone may use it)
#   runtime        the thread pool                       core
#   data           data file readers, the goals form     core, json
#   mcap           the MCAP container                    (leaf)
#   dds            Cyclone DDS transport, IDL types      core
#   client         blocking HTTP/WebSocket client        (leaf)
add_subdirectory(observability)
add_subdirectory(json)
add_subdirectory(runtime)
add_subdirectory(data)
add_subdirectory(mcap)
add_subdirectory(dds)
add_subdirectory(client)
