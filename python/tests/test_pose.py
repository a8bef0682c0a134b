"""bodymodel.pose and the TrackingModel: poses of the shipped sample on numpy arrays, their
shapes, and the errors. Run by CTest like test_bodymodel.py; alone: PYTHONPATH=build/python
/usr/bin/python3 -m unittest discover python/tests -p 'test_pose.py'."""

import pathlib
import tempfile
import unittest

import numpy as np

import bodymodel

SOURCE = pathlib.Path(__file__).resolve().parents[2]
RECIPE = SOURCE / "samples" / "albifrons" / "recipe.toml"

_built = None


def built():
    """The sample built once, and its tracking.json written once."""
    global _built
    if _built is None:
        model = bodymodel.build(RECIPE)
        folder = tempfile.TemporaryDirectory()
        model.write(pathlib.Path(folder.name) / "out")
        _built = (model, folder, pathlib.Path(folder.name) / "out" / "tracking.json")
    return _built


class PoseArrays(unittest.TestCase):
    def setUp(self):
        self.model, _, self.tracking_json = built()

    def test_one_pose_gives_n_by_3_and_zero_is_the_rest_mesh(self):
        posed = self.model.pose(np.zeros(8))
        self.assertEqual(posed.shape, (86, 3))
        self.assertEqual(posed.dtype, np.float64)
        np.testing.assert_array_equal(posed, self.model.low.vertices)
        high = self.model.pose(np.zeros(8), mesh="high")
        np.testing.assert_array_equal(high, self.model.high.vertices)

    def test_f_by_8_gives_f_by_n_by_3_and_each_field_its_own_pose(self):
        rng = np.random.default_rng(3)
        dof = np.column_stack([rng.uniform(-50, 50, (20, 3)), rng.uniform(-90, 90, (20, 3)), rng.uniform(-20, 20, (20, 2))])
        posed = bodymodel.pose(self.tracking_json, dof)
        self.assertEqual(posed.shape, (20, 86, 3))
        for f in (0, 7, 19):
            np.testing.assert_array_equal(posed[f], bodymodel.pose(self.tracking_json, dof[f]))
        # Lists, Fortran-ordered and integer arrays are taken as numbers.
        np.testing.assert_array_equal(bodymodel.pose(self.tracking_json, np.asfortranarray(dof)), posed)
        self.assertEqual(bodymodel.pose(self.tracking_json, [[0] * 8, [1] * 8]).shape, (2, 86, 3))
        self.assertEqual(bodymodel.pose(self.tracking_json, np.zeros((0, 8))).shape, (0, 86, 3))

    def test_tracking_json_a_model_and_a_tracking_model_pose_alike(self):
        dof = [10, -5, 3, 30, 10, -20, 15, -8]
        t = bodymodel.tracking_model(self.tracking_json)
        self.assertEqual(t.grid, (15, 6))
        self.assertEqual(t.vertices.shape, (86, 3))
        self.assertEqual(t.midline.shape, (16, 3))
        np.testing.assert_allclose(t.rigid_length_mm, 0.4 * t.length_mm)
        a = bodymodel.pose(self.tracking_json, dof)
        np.testing.assert_array_equal(t.pose(dof), a)
        np.testing.assert_array_equal(bodymodel.pose(self.model, dof), a)
        np.testing.assert_array_equal(self.model.pose(dof), a)

    def test_translation_yaw_bend_and_scale(self):
        t = self.model.tracking_model()
        rest = t.vertices
        np.testing.assert_allclose(t.pose([1, 2, 3, 0, 0, 0, 0, 0]), rest + [1, 2, 3], atol=1e-12)
        yawed = t.pose([0, 0, 0, 90, 0, 0, 0, 0])
        np.testing.assert_allclose(yawed, np.column_stack([-rest[:, 1], rest[:, 0], rest[:, 2]]), atol=1e-9)
        bent = t.pose([0, 0, 0, 0, 0, 0, 12, 0])
        self.assertAlmostEqual(bent[-1, 1] - rest[-1, 1], 12, places=9)
        self.assertLess(np.abs(bent[:30] - rest[:30]).max(), 1e-9)  # the rigid body's first five rings
        self.assertAlmostEqual(t.pose(np.zeros(8), scale=1.1)[-1, 0], 1.1 * rest[-1, 0], places=9)
        self.assertAlmostEqual(t.pose(np.zeros(8), length_mm=150)[-1, 0], 150, places=9)
        tall = t.pose(np.zeros(8), scale=(1, 1, 2))
        np.testing.assert_allclose(tall[:, 2], 2 * rest[:, 2])

    def test_tables(self):
        t = self.model.tracking_model("high")
        faces, nodes = t.tables()
        self.assertEqual(faces.shape, (1540, 9))
        self.assertEqual(nodes.shape, (1520, 9))
        posed = t.pose([0, 0, 0, 45, 0, 0, 20, 0])
        pf, _ = t.tables(posed)
        self.assertAlmostEqual(pf[:, 6].sum() / faces[:, 6].sum(), 1, delta=0.01)
        np.testing.assert_array_equal(pf[:, 7:], faces[:, 7:])  # body coordinates at rest


class PoseErrors(unittest.TestCase):
    def setUp(self):
        self.model, _, self.tracking_json = built()

    def test_wrong_shapes_raise_value_error(self):
        for bad in (np.zeros(7), np.zeros((3, 9)), np.zeros((2, 2, 8)), 5.0):
            with self.assertRaises(ValueError) as caught:
                bodymodel.pose(self.tracking_json, bad)
            self.assertIn("(F, 8)", str(caught.exception))

    def test_not_numbers_raise_type_or_value_error(self):
        with self.assertRaises((TypeError, ValueError)):
            bodymodel.pose(self.tracking_json, ["a"] * 8)

    def test_nan_and_too_big_a_bend_raise_bodymodel_error(self):
        dof = np.zeros((3, 8))
        dof[1, 4] = np.nan
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.pose(self.tracking_json, dof)
        self.assertEqual(caught.exception.kind, "input")
        self.assertIn("pitch", str(caught.exception))
        self.assertIn("row 1 of the DOF", str(caught.exception))
        with self.assertRaises(bodymodel.Error) as caught:
            self.model.pose([0, 0, 0, 0, 0, 0, 500, 0])
        self.assertIn("bending part", str(caught.exception))

    def test_bad_tracking_scale_and_mesh(self):
        with self.assertRaises(TypeError):
            bodymodel.pose(42, np.zeros(8))
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.pose(RECIPE, np.zeros(8))  # not a tracking.json
        self.assertEqual(caught.exception.kind, "input")
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.pose("/nonexistent/tracking.json", np.zeros(8))
        self.assertEqual(caught.exception.kind, "io")
        with self.assertRaises(ValueError):
            self.model.pose(np.zeros(8), scale=1.1, length_mm=100)
        with self.assertRaises(ValueError):
            self.model.pose(np.zeros(8), scale=(1, 2))
        with self.assertRaises(bodymodel.Error):
            self.model.pose(np.zeros(8), scale=-1)
        with self.assertRaises(ValueError):
            self.model.pose(np.zeros(8), mesh="medium")


if __name__ == "__main__":
    unittest.main()
