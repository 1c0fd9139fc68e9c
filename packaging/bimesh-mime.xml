<?xml version="1.0" encoding="UTF-8"?>
<!-- Mesh formats bimesh reads and writes that shared-mime-info does not know (model/stl and
     model/obj it does), and bimesh studio sessions. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/x-geomview-off">
    <comment>OFF surface mesh</comment>
    <comment xml:lang="de">OFF-Oberflächennetz</comment>
    <sub-class-of type="text/plain"/>
    <magic priority="50"><match type="string" value="OFF" offset="0"/></magic>
    <glob pattern="*.off"/>
  </mime-type>
  <mime-type type="model/x-ply">
    <comment>PLY polygon mesh</comment>
    <comment xml:lang="de">PLY-Polygonnetz</comment>
    <magic priority="50"><match type="string" value="ply\n" offset="0"/></magic>
    <glob pattern="*.ply"/>
  </mime-type>
  <mime-type type="application/x-vtk">
    <comment>VTK legacy data file</comment>
    <comment xml:lang="de">VTK-Datendatei (Legacy-Format)</comment>
    <magic priority="50"><match type="string" value="# vtk DataFile" offset="0"/></magic>
    <glob pattern="*.vtk"/>
  </mime-type>
  <mime-type type="application/x-vtk-unstructured-grid">
    <comment>VTK XML unstructured grid</comment>
    <comment xml:lang="de">VTK-XML-Gitter (unstrukturiert)</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.vtu"/>
  </mime-type>
  <mime-type type="application/x-vtk-polydata">
    <comment>VTK XML polygon data</comment>
    <comment xml:lang="de">VTK-XML-Polygondaten</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.vtp"/>
  </mime-type>
  <mime-type type="model/x-gmsh">
    <comment>Gmsh mesh</comment>
    <comment xml:lang="de">Gmsh-Netz</comment>
    <magic priority="50"><match type="string" value="$MeshFormat" offset="0"/></magic>
    <glob pattern="*.msh"/>
  </mime-type>
  <mime-type type="model/x-medit-mesh">
    <comment>Medit or MCell mesh</comment>
    <comment xml:lang="de">Medit- oder MCell-Netz</comment>
    <magic priority="40"><match type="string" value="MeshVersionFormatted" offset="0"/></magic>
    <glob pattern="*.mesh"/>
  </mime-type>
  <mime-type type="application/x-bimesh-session">
    <comment>bimesh studio session</comment>
    <comment xml:lang="de">bimesh-studio-Sitzung</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.bimesh-session"/>
  </mime-type>
</mime-info>
