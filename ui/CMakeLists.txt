# The studio's layers over the engine:
#   harley_vtk  the engine's meshes as VTK data sets and the .vtu writer (VTK only, no Qt: the CLI uses it);
#   harley_ui   the Qt6 application: render bridge, document model, panels, main window.
# Debian 12's VTK Qt module is built against Qt5, so only VTK's non-Qt modules are linked and the bridge to a
# QOpenGLWidget is our own (render/VtkRenderWidget).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 RenderingAnnotation
  RenderingFreeType InteractionStyle IOXML IOParallelXML IOImage IOLegacy)
# Concurrent: the background work (model/Worker: QtConcurrent::run and QFutureWatcher); qt6-base-dev has it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGLWidgets Concurrent)

add_library(harley_vtk STATIC
  vtk/MeshToVtk.cpp
  vtk/VtuWriter.cpp
  vtk/PvtuWriter.cpp
  vtk/VtkFormats.cpp
  vtk/AllMeshFormats.cpp
  vtk/IncrementalUpdate.cpp
  vtk/VtkSolutionReader.cpp
  vtk/VtkSolutionWriter.cpp
  vtk/VtkSolutionFormats.cpp
)
target_include_directories(harley_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(harley_vtk PUBLIC harley_core harley_cgns ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS harley_vtk MODULES ${VTK_LIBRARIES})
# Linked into the studio and the tests, and into harley's VTK formats module (app/format-modules), a shared
# object.
set_target_properties(harley_vtk PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(CMAKE_AUTOMOC ON)
# The icon and the licences the About dialog shows (resources/studio_resources.qrc), compiled in by rcc.
set(CMAKE_AUTORCC ON)
# The project's version for the About dialog (Version.h, generated).
configure_file(Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/Version.h @ONLY)
# Where Help > User guide finds the installed guide (cmake/Packaging.cmake installs it in
# datadir/doc/harley-studio), relative to the programs' folder.
include(GNUInstallDirs)
file(RELATIVE_PATH HARLEY_DOC_DIR_FROM_BIN /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${CMAKE_INSTALL_DATADIR}/doc/harley-studio)
configure_file(DocPaths.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/DocPaths.h @ONLY)
add_library(harley_ui STATIC
  ${PROJECT_SOURCE_DIR}/resources/studio_resources.qrc
  model/AppResources.cpp
  model/Autosave.cpp
  model/GridSnapshot.cpp
  model/OpenFile.cpp
  model/AirfoilImport.cpp
  model/BackgroundTask.cpp
  model/Worker.cpp
  model/Settings.cpp
  model/OperationSettings.cpp
  model/SizeSettings.cpp
  model/LayerSettings.cpp
  model/SizeFieldTask.cpp
  model/SizeStatisticsTask.cpp
  model/CellCorners.cpp
  panels/AboutDialog.cpp
  panels/RecoveryPrompt.cpp
  render/VtkRenderWidget.cpp
  render/MeshView.cpp
  render/MeshScene.cpp
  render/RenderData.cpp
  render/ScaleBar.cpp
  render/ColourLegend.cpp
  render/MarkerColours.cpp
  render/CellNumbers.cpp
  render/VertexClustering.cpp
  render/InteractionLod.cpp
  model/Document.cpp
  model/DeferredCopy.cpp
  model/EngineJob.cpp
  model/MeshOperations.cpp
  model/Fields.cpp
  model/PartitionState.cpp
  model/PartitionExport.cpp
  render/ContourLines.cpp
  render/SizeFieldPicture.cpp
  render/PartitionOverlay.cpp
  panels/PartitionPanel.cpp
  panels/SizePanel.cpp
  MainWindowOpen.cpp
  MainWindowPartition.cpp
  MainWindowExport.cpp
  MainWindowSize.cpp
  MainWindowLayers.cpp
  model/LayerOperation.cpp
  panels/LayerPanel.cpp
  model/UnsavedChanges.cpp
  model/EditController.cpp
  model/Picking.cpp
  model/RecentFiles.cpp
  model/MeasureHistogram.cpp
  model/QualityReport.cpp
  panels/InputPanel.cpp
  panels/TriangulatePanel.cpp
  panels/QualityPanel.cpp
  panels/HistogramWidget.cpp
  panels/DocumentWindow.cpp
  model/UserGuide.cpp
  panels/PassPlot.cpp
  panels/RefinementPanel.cpp
  panels/SmoothingPanel.cpp
  panels/DisplayPanel.cpp
  panels/ViewActions.cpp
  panels/AdaptPanel.cpp
  panels/LogPanel.cpp
  panels/JobProgress.cpp
  panels/ExportDialog.cpp
  panels/SolverFileDialogs.cpp
  panels/PanelsMenu.cpp
  panels/PropertiesPanel.cpp
  tools/EditTool.cpp
  tools/ClickTools.cpp
  tools/MoveTool.cpp
  tools/RegionTool.cpp
  tools/EditToolbar.cpp
  panels/ConsolePanel.cpp
  KeyboardRules.cpp
  commands/CommandLine.cpp
  commands/CommandRegistry.cpp
  commands/StudioCommands.cpp
  commands/CommandScript.cpp
  commands/PartitionCommands.cpp
  commands/QualityCommands.cpp
  commands/SizeCommands.cpp
  commands/LayerCommands.cpp
  commands/HelpCommands.cpp
  commands/HistoryCommands.cpp
  commands/EditCommands.cpp
  commands/ActionBinding.cpp
  commands/ViewCommands.cpp
  commands/RegionCommands.cpp
  commands/SolverCommands.cpp
  model/DisplaySettings.cpp
  DisplayBinding.cpp
  MainWindow.cpp
)
target_include_directories(harley_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(harley_ui PUBLIC harley_vtk Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent)
vtk_module_autoinit(TARGETS harley_ui MODULES ${VTK_LIBRARIES})
