# UAV lane mapping (uav-orchard-lane-mapping paper). So far: the CSF library.
add_subdirectory(csf)
