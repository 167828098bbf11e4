# One folder per namespace; each adds its sources to harmonav_core.
foreach(ns common fuzzy control sim vision robot nav)
  add_subdirectory(${ns})
endforeach()
