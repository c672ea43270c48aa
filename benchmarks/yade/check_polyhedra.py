# Exits 0 when this yade has its Polyhedra engine (built with CGAL), 1 otherwise (benchmarks/yade_vs_demsph.sh).
import sys

try:
    from yade import polyhedra_utils  # noqa: F401
    Ig2_Polyhedra_Polyhedra_PolyhedraGeom()
    Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()
except Exception as e:  # an older or CGAL-less build
    sys.stderr.write("check_polyhedra.py: no Polyhedra engine (%s)\n" % e)
    sys.exit(1)
print("Polyhedra engine present, yade " + version)
sys.exit(0)
