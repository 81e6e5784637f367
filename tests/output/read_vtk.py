#!/usr/bin/python3
"""Reads stemsim output back with independent readers, for tests/output.

  read_vtk.py series DIR   -> per .pvd DataSet: a line
       "<series> frame=<i> part=<p> time=<t> file=<name> points=<n> cells=<m> [d_max=<lo>,<hi>]
        [link_id=<lo>,<hi>]", frame counting the DataSets of part 0
     read with vtk.vtkXMLPolyDataReader (the .pvd is parsed with xml.etree).
  read_vtk.py svg FILE     -> "svg ok title=<title> polylines=<n> texts=<n>" via xml.etree.
Exit 3 with "NO_VTK: <reason>" when the vtk module is missing.
"""
import os
import sys
import xml.etree.ElementTree as ET


def read_series(directory):
    try:
        import vtk  # noqa: F401  (python3-vtk9)
        from vtk import vtkXMLPolyDataReader
    except Exception as error:  # pragma: no cover - depends on the machine
        print(f"NO_VTK: {error}")
        return 3
    for name in ("stems", "links"):
        pvd = ET.parse(os.path.join(directory, name + ".pvd")).getroot()
        assert pvd.tag == "VTKFile" and pvd.get("type") == "Collection", pvd.tag
        frame = -1
        for data_set in pvd.find("Collection").findall("DataSet"):
            if data_set.get("part") == "0":
                frame += 1
            path = os.path.join(directory, data_set.get("file"))
            if not os.path.exists(path):
                print(f"MISSING {path}")
                return 1
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(path)
            reader.Update()
            if reader.GetErrorCode() != 0:
                print(f"READ_ERROR {path}")
                return 1
            poly = reader.GetOutput()
            line = (f"{name} frame={frame} part={data_set.get('part')} "
                    f"time={data_set.get('timestep')} file={data_set.get('file')} "
                    f"points={poly.GetNumberOfPoints()} cells={poly.GetNumberOfCells()}")
            for array, data in (("d_max", poly.GetPointData()),
                                ("radius", poly.GetPointData()),
                                ("stem", poly.GetCellData()),
                                ("link_id", poly.GetCellData())):
                values = data.GetArray(array)
                if values is not None and values.GetNumberOfTuples() > 0:
                    lo, hi = values.GetRange()
                    line += f" {array}={lo!r},{hi!r}"
            print(line)
    return 0


def read_svg(path):
    root = ET.parse(path).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    assert root.tag == ns + "svg", root.tag
    title = root.find(ns + "title").text
    polylines = len(root.findall(f".//{ns}polyline"))
    texts = len(root.findall(f".//{ns}text"))
    print(f"svg ok title={title} polylines={polylines} texts={texts}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("series", "svg"):
        print(__doc__)
        sys.exit(2)
    sys.exit(read_series(sys.argv[2]) if sys.argv[1] == "series" else read_svg(sys.argv[2]))
