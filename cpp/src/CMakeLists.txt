# One folder per namespace; each adds its sources to harmonav_core.
foreach(ns common fuzzy control sim protocol robot)
  add_subdirectory(${ns})
endforeach()
add_subdirectory(optim)
add_subdirectory(design)

# Vision, robot and navigation (sect. 4).
foreach(ns vision robot nav)
  add_subdirectory(${ns})
endforeach()
