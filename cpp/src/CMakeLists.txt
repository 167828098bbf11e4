# One folder per namespace; each adds its sources to harmonav_core.
foreach(ns common fuzzy control sim protocol robot mcap)
  add_subdirectory(${ns})
endforeach()
add_subdirectory(optim)
add_subdirectory(design)

# Vision and navigation (sect. 4; robot is in the list above).
foreach(ns vision nav)
  add_subdirectory(${ns})
endforeach()
