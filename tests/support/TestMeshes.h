#pragma once
// Small meshes with known properties, built in code so tests need no files.

#include <bimesh/core/Error.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>

#include <filesystem>
#include <string>

namespace bimesh::test {

// Unit cube [0,1]^3 as 12 outward triangles (8 vertices).
TriangleArrays cubeSurface();
// Icosahedron subdivided `levels` times and projected on the sphere of `radius`.
TriangleArrays icosphere(int levels, double radius = 1.0);
// Torus with major radius R, minor radius r, n x m quads split into triangles.
TriangleArrays torus(double R, double r, int n, int m);
// n^3 cubes of size h, each split into 6 Kuhn tets (a conforming, positively oriented mesh),
// with region 1 for cubes with x < n/2 and 2 otherwise, and boundary faces marked 1 (or 2 on
// the x = 0 side).
TetMesh cubeTets(int n, double h = 1.0);

// A fresh empty folder for one test's files.
std::filesystem::path scratchDir(const std::string& name);

// shared/data, or empty when it is not there.
std::filesystem::path sharedData();
std::string readText(const std::filesystem::path& path);
void writeText(const std::filesystem::path& path, const std::string& text);

// Runs a shell command line with its output (both streams) to `log`; its exit code, -1 when it
// did not exit normally.
int runLogged(const std::string& commandLine, const std::filesystem::path& log);

// The message of the InputError that reading the file gives, or "" when it reads.
std::string errorReading(const std::filesystem::path& path);

}  // namespace bimesh::test
