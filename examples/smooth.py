# meshsmooth from Python: read, measure, smooth, step, save. Usage: python3 smooth.py IN OUT
import sys

import meshsmooth

mesh = meshsmooth.read(sys.argv[1])                     # a meshsmooth.Mesh of NumPy arrays
print("before:", meshsmooth.stats(mesh)["quality"])     # the `meshsmooth stats --json` schema
points, report = meshsmooth.smooth(mesh, cycles=30, stretch=2.0)
print("after:", report["after"]["quality"], len(report["cycles"]), "cycles")

smoother = meshsmooth.Smoother(mesh)                    # or step through the cycles
for _ in range(5):
    cycle = smoother.step()
    print(f"cycle {cycle['cycle']}: mean {cycle['mean']:.4f} min {cycle['min']:.4f}")
meshsmooth.write(sys.argv[2], points, mesh.cells, quality=meshsmooth.quality(points, mesh.cells))
