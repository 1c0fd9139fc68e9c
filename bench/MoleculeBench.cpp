// Molecular surfaces of a protein of about 10,000 atoms (1AFS with hydrogens, from PDB2PQR):
// SES, SAS and Gaussian at the stage's default resolution, with the time of each phase.
//
// Usage: bimesh_bench_molecule [FILE]   (default shared/data/molecule/1afs_amber.pqr)

#include <bimesh/io/MeshIO.h>
#include <bimesh/molecule/MolecularSurface.h>

#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace bimesh;

int main(int argc, char** argv) {
  const std::filesystem::path file = argc > 1 ? argv[1] : BIMESH_BENCH_MOLECULE;
  double load[1] = {0};
  getloadavg(load, 1);
  auto molecule = readFile(file).data.get<Molecule>();
  if (!molecule) {
    std::fprintf(stderr, "%s is not a molecule\n", file.c_str());
    return 1;
  }
  const SelectedAtoms atoms = selectAtoms(*molecule, {});
  std::printf("%s: %zu atoms (%zu selected); %d threads; load average %.1f when started\n", file.c_str(), molecule->atoms.size(),
              atoms.spheres.size(), tbb::info::default_concurrency(), load[0]);
  for (auto [name, kind] : {std::pair{"SES", MolecularSurfaceKind::SolventExcluded}, std::pair{"SAS", MolecularSurfaceKind::SolventAccessible},
                            std::pair{"Gaussian", MolecularSurfaceKind::Gaussian}}) {
    MolecularSurfaceOptions o;
    o.kind = kind;
    ProgressSink sink;
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const auto start = std::chrono::steady_clock::now();
    const MolecularSurfaceResult r = molecularSurface(atoms.spheres, o, Progress(sink));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    const double cpu = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
    std::printf("%-8s %6.2f s (CPU %6.2f s): %zu triangles, area %.0f Å², angles %.1f..%.1f°; phases:", name, wall, cpu,
                r.mesh.n_faces(), r.metrics.number("surface.area"), r.metrics.number("surface.min_angle"),
                r.metrics.number("surface.max_angle"));
    for (const Metric& m : r.metrics.items())
      if (m.key.rfind("seconds.", 0) == 0) std::printf(" %s %.2f", m.key.c_str() + 8, r.metrics.number(m.key));
    std::printf("\n");
  }
  return 0;
}
