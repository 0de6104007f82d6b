

def test_the_closed_form_normals_are_occt_s_on_every_analytic_surface():
    from supermodel_wb.oracle_input import _array, _normals

    shapes = [Part.makeCylinder(3, 5, V(1, 2, 3), V(0.3, 0.2, 1)),
              Part.makeCone(4, 1, 6, V(1, 0, 0), V(1, 1, 0)), Part.makeCone(1, 4, 6),
              Part.makeSphere(5, V(1, 1, 1)), Part.makeTorus(10, 2, V(0, 1, 0), V(0, 0.5, 1))]
    checked = set()
    for shape in shapes:
        for face in shape.Faces:
            if isinstance(face.Surface, Part.Plane):
                continue
            points, _ = face.tessellate(0.05)
            exact = _array(face.normalAt(*face.Surface.parameter(p)) for p in points)
            found = _normals(face, _array(points), points)
            cosines = np.abs(np.einsum("ij,ij->i", exact, found))
            assert cosines.min() == pytest.approx(1.0, abs=1e-9), type(face.Surface).__name__
            checked.add(type(face.Surface).__name__)
    assert checked == {"Cylinder", "Cone", "Sphere", "Toroid"}
