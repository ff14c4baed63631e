add_subdirectory(harley)
if(TARGET harley_ui)
  add_subdirectory(harley-studio)
endif()
