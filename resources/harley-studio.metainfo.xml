<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata for software centres; installed to share/metainfo. -->
<component type="desktop-application">
  <id>harley-studio</id>
  <metadata_license>FSFAP</metadata_license>
  <name>HARLEY Studio</name>
  <summary>Triangulate, refine, smooth and adapt 2-D meshes for CFD</summary>
  <description>
    <p>
      HARLEY Studio brings back NASA's HARLEY mesh generator: incremental point insertion with local edge
      swapping, MaxMin (Delaunay) and MinMax triangulations, computed with exact geometric predicates.
    </p>
    <p>
      It triangulates point clouds and domains bounded by curves (airfoils, channels), refines them to a
      target aspect ratio or minimum angle, smooths them, adapts them to a flow solution, and writes HARLEY
      grid files and VTK unstructured grids for ParaView. The command-line program harley takes the
      manual's flags and files.
    </p>
  </description>
  <launchable type="desktop-id">harley-studio.desktop</launchable>
  <provides>
    <binary>harley-studio</binary>
    <binary>harley</binary>
    <binary>harley-field</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-16"/>
  </releases>
</component>
