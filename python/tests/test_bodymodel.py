"""The Python module bodymodel: builds of the shipped sample, the arrays and figures of the
model, writing its outputs, and errors. Run by CTest with PYTHONPATH at the built module
(one CTest test per TestCase class); alone: PYTHONPATH=build/python /usr/bin/python3 -m unittest
discover python/tests."""

import json
import os
import pathlib
import tempfile
import threading
import time
import unittest

import numpy as np

import bodymodel

SOURCE = pathlib.Path(__file__).resolve().parents[2]
SAMPLE = SOURCE / "samples" / "albifrons"
RECIPE = SAMPLE / "recipe.toml"

_sample_model = None


def sample_model():
    """The sample built once for the classes that only read it."""
    global _sample_model
    if _sample_model is None:
        _sample_model = bodymodel.build(RECIPE)
    return _sample_model


class SampleMeshes(unittest.TestCase):
    """The sample recipe's three meshes: counts the recipe asks for, and closed surfaces."""

    @classmethod
    def setUpClass(cls):
        cls.m = sample_model()

    def test_low_grid_is_15_by_6(self):
        low = self.m.low
        self.assertEqual(low.vertices.shape, (86, 3))
        self.assertEqual(low.vertices.dtype, np.float64)
        self.assertEqual(len(low.faces), 90)
        self.assertEqual(low.faces.shape, (90, 4))
        self.assertEqual(low.faces.dtype, np.int64)
        self.assertEqual(low.grid, (15, 6))
        # Two pole fans of 6 triangles, the rest quads.
        self.assertEqual(int((low.faces[:, 3] == -1).sum()), 12)
        self.assertEqual(low.triangles.shape, (12 + 2 * 78, 3))

    def test_high_grid_is_70_by_22(self):
        high = self.m.high
        self.assertEqual(high.vertices.shape, (1520, 3))
        self.assertEqual(len(high.faces), 1540)
        self.assertEqual(high.grid, (70, 22))

    def test_indices_name_vertices(self):
        for mesh in (self.m.low, self.m.high, self.m.print_mesh):
            used = mesh.faces[mesh.faces >= 0]
            self.assertEqual(used.min(), 0)
            self.assertEqual(used.max(), len(mesh.vertices) - 1)
            self.assertTrue(np.all(mesh.faces >= -1))

    def test_quads_split_a_c(self):
        low = self.m.low
        expected = []
        for a, b, c, d in low.faces.tolist():
            expected.append([a, b, c])
            if d != -1:
                expected.append([a, c, d])
        self.assertEqual(low.triangles.tolist(), expected)

    def test_print_mesh_is_closed_and_fine(self):
        p = self.m.print_mesh
        self.assertIsNone(p.grid)
        self.assertTrue(np.all(p.faces[:, 3] == -1))
        self.assertGreater(len(p.triangles), 10000)
        # Closed: every edge is shared by exactly two triangles, once in each direction.
        t = p.triangles
        directed = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
        as_keys = directed[:, 0] * len(p.vertices) + directed[:, 1]
        reverse = directed[:, 1] * len(p.vertices) + directed[:, 0]
        self.assertEqual(len(np.unique(as_keys)), len(as_keys))
        self.assertTrue(np.all(np.isin(reverse, as_keys)))
        # V - E + F = 2 for a sphere-like body.
        self.assertEqual(len(p.vertices) - len(as_keys) // 2 + len(t), 2)

    def test_arrays_are_read_only(self):
        with self.assertRaises(ValueError):
            self.m.low.vertices[0, 0] = 1.0

    def test_meshes_lie_in_the_body_frame(self):
        # Origin at the snout tip, +x toward the tail: the grid meshes' first node is the snout
        # pole S(u, 0), their last the tail pole S(u, 1), about body_length_mm apart along x.
        snout, tail = self.m.surface.evaluate(0.0, [0.0, 1.0])
        for mesh in (self.m.low, self.m.high):
            np.testing.assert_allclose(mesh.vertices[0], snout, atol=1e-9)
            np.testing.assert_allclose(mesh.vertices[-1], tail, atol=1e-9)
        self.assertLess(np.linalg.norm(snout), 0.5)
        self.assertAlmostEqual(tail[0], self.m.body_length_mm, delta=0.5)
        self.assertAlmostEqual(self.m.body_length_mm, 190.0, delta=1.0)  # the simulated cast's length
        lo, hi = self.m.print_mesh.vertices.min(0), self.m.print_mesh.vertices.max(0)
        self.assertAlmostEqual(lo[0], snout[0], delta=0.05)
        self.assertAlmostEqual(hi[0], tail[0], delta=0.05)


class SampleSurface(unittest.TestCase):
    """Surface.evaluate: broadcasting, poles, periodicity, agreement with the meshes."""

    @classmethod
    def setUpClass(cls):
        cls.s = sample_model().surface

    def test_scalar_gives_one_point(self):
        self.assertEqual(self.s.evaluate(0.25, 0.5).shape, (3,))

    def test_arrays_broadcast(self):
        u = np.linspace(0, 1, 7, endpoint=False)
        v = np.linspace(0, 1, 5)
        self.assertEqual(self.s.evaluate(u, 0.5).shape, (7, 3))
        self.assertEqual(self.s.evaluate(u[:, None], v[None, :]).shape, (7, 5, 3))
        grid = self.s.evaluate(u[:, None], v[None, :])
        np.testing.assert_array_equal(grid[3, 2], self.s.evaluate(u[3], v[2]))

    def test_poles(self):
        u = np.linspace(0, 1, 24, endpoint=False)
        for v in (0.0, 1.0):
            points = self.s.evaluate(u, v)
            self.assertLess(np.abs(points - points[0]).max(), 1e-9)  # every u: one point
        # The poles are the ends of the body along x.
        along = self.s.evaluate(u[:, None], np.linspace(0, 1, 101)[None, :])
        self.assertAlmostEqual(along[..., 0].min(), self.s.evaluate(0, 0)[0], delta=0.05)
        self.assertAlmostEqual(along[..., 0].max(), self.s.evaluate(0, 1)[0], delta=0.05)

    def test_periodic_in_u(self):
        np.testing.assert_allclose(self.s.evaluate(1.3, 0.4), self.s.evaluate(0.3, 0.4), atol=1e-9)

    def test_grid_nodes_lie_on_the_surface(self):
        # The dorsal node of each ring of the low mesh is S(0, v) for some v: it has the
        # surface's dorsal profile height at its x.
        v = np.linspace(0, 1, 4001)
        dorsal = self.s.evaluate(0.0, v)
        low = sample_model().low.vertices
        for ring in range(14):
            node = low[1 + 6 * ring]
            z = np.interp(node[0], dorsal[:, 0], dorsal[:, 2])
            self.assertAlmostEqual(node[2], z, delta=0.01)

    def test_v_outside_0_1_raises(self):
        with self.assertRaises(ValueError):
            self.s.evaluate(0.0, 1.5)
        with self.assertRaises(ValueError):
            self.s.evaluate(np.nan, 0.5)

    def test_stations_and_control_points(self):
        st = self.s.stations
        self.assertEqual(st, sorted(st))
        self.assertTrue(0 < st[0] and st[-1] < 1)
        around, along = self.s.control_points
        self.assertGreater(around, 3)
        self.assertGreater(along, len(st))


class SampleFigures(unittest.TestCase):
    """quality, manifest, recipe, timings and warnings as the program reports them."""

    @classmethod
    def setUpClass(cls):
        cls.m = sample_model()

    def test_quality(self):
        q = self.m.quality
        self.assertLess(q["rms_mm"], 0.25)
        self.assertLessEqual(q["rms_mm"], q["max_mm"])
        self.assertEqual(q["points"], sum(c["points"] for c in q["curves"]))
        self.assertEqual(q["points"], 473)  # the sample session's points after cleaning
        self.assertTrue(q["print"]["watertight"])
        self.assertLessEqual(q["print"]["max_chord_mm"], 0.0042)
        self.assertEqual(q["print"]["triangles"], len(self.m.print_mesh.triangles))

    def test_manifest(self):
        man = self.m.manifest
        self.assertEqual(man["quality"], self.m.quality)
        self.assertEqual(man["body_length_mm"], self.m.body_length_mm)
        self.assertEqual(man["units"], "mm")
        self.assertTrue(man["tool"].startswith("bodymodel " + bodymodel.__version__))

    def test_recipe_values(self):
        r = self.m.recipe
        self.assertEqual(r["outputs.low"], "15x6")
        self.assertEqual(r["outputs.high"], "70x22")
        self.assertEqual(r["input.units"], "mm")
        self.assertEqual(r["tolerances.digitizer_mm"], 0.2)
        self.assertEqual(r["tolerances.print_mm"], 0.0042)
        self.assertIs(r["sweep.maintain_height"], False)
        self.assertIsNone(r["outputs.print_triangles"])
        self.assertEqual(r["input.files"], [str(SAMPLE / "session.txt")])
        self.assertIn("stl", r["outputs.formats"])

    def test_timings_and_warnings(self):
        t = self.m.timings
        self.assertEqual(list(t)[:5], ["read", "curves", "correction", "correction figure", "sweep"])  # the sample has a lateral photo
        self.assertTrue(all(ms >= 0 for ms in t.values()))
        self.assertIsInstance(self.m.warnings, list)
        self.assertTrue(all(isinstance(w, str) for w in self.m.warnings))

    def test_docstrings(self):
        for thing in (bodymodel, bodymodel.build, bodymodel.Error, bodymodel.Model, bodymodel.Mesh,
                      bodymodel.Surface, bodymodel.Model.write, bodymodel.Surface.evaluate):
            self.assertTrue(thing.__doc__, thing)


class Keywords(unittest.TestCase):
    """Recipe options as keywords: from digitizer files alone, and overriding a recipe."""

    def test_session_with_the_recipes_units_matches_the_recipe(self):
        m = bodymodel.build([SAMPLE / "session.txt"], units="mm", digitizer_mm=0.2)
        ref = sample_model()
        np.testing.assert_array_equal(m.low.vertices, ref.low.vertices)
        np.testing.assert_array_equal(m.high.faces, ref.high.faces)
        self.assertEqual(m.quality["rms_mm"], ref.quality["rms_mm"])
        self.assertEqual(m.recipe["input.files"], [str(SAMPLE / "session.txt")])

    def test_options_override_the_recipe(self):
        m = bodymodel.build(str(RECIPE), low="10x4", high="20x8", maintain_height=True, print_mm=0.02,
                            formats=("stl",), specimen='cast "3" \\ left', threads=2)
        self.assertEqual(m.recipe["specimen"], 'cast "3" \\ left')
        self.assertEqual(m.low.vertices.shape, (9 * 4 + 2, 3))
        self.assertEqual(len(m.low.faces), 40)
        self.assertEqual(m.high.grid, (20, 8))
        self.assertIs(m.recipe["sweep.maintain_height"], True)
        self.assertEqual(m.recipe["tolerances.print_mm"], 0.02)
        self.assertEqual(m.recipe["outputs.formats"], ["stl"])
        self.assertLess(len(m.print_mesh.triangles), len(sample_model().print_mesh.triangles))

    def test_an_int_is_a_number_and_a_whole_key_works_too(self):
        m = bodymodel.build(RECIPE, **{"tolerances.surface_mm": 1, "print_triangles": 20000})
        self.assertEqual(m.recipe["tolerances.surface_mm"], 1.0)
        self.assertAlmostEqual(len(m.print_mesh.triangles), 20000, delta=200)  # within 1 %

    def test_strict_turns_a_missed_tolerance_into_an_error(self):
        relaxed = bodymodel.build(RECIPE, surface_mm=0.01)
        self.assertTrue(any("tolerances.surface_mm" in w for w in relaxed.warnings))
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.build(RECIPE, surface_mm=0.01, strict=True)
        self.assertIn("tolerances.surface_mm", str(caught.exception))
        with self.assertRaises(TypeError):
            bodymodel.build(RECIPE, strict="yes")

    def test_unknown_keyword_raises_type_error_naming_it(self):
        with self.assertRaisesRegex(TypeError, "'print_tolerance'"):
            bodymodel.build(RECIPE, print_tolerance=0.01)

    def test_wrong_types_raise_type_error_naming_the_keyword(self):
        for keyword, value in (("print_mm", "fine"), ("print_mm", True), ("maintain_height", 1),
                               ("print_triangles", 2000.0), ("units", 25.4), ("formats", "stl"),
                               ("formats", ["stl", 3]), ("threads", 1.5)):
            with self.subTest(keyword=keyword, value=value):
                with self.assertRaisesRegex(TypeError, f"'{keyword}'"):
                    bodymodel.build(RECIPE, **{keyword: value})

    def test_bad_values_raise_errors_naming_the_keyword(self):
        for keyword, value, text in (("low", "15by6", "grid size '15by6'"),
                                     ("print_mm", -1.0, "'tolerances.print_mm' must be a positive number"),
                                     ("units", "furlongs", "unknown unit 'furlongs'"),
                                     ("formats", ["stl", "dwg"], "unknown output format 'dwg'")):
            with self.subTest(keyword=keyword):
                with self.assertRaises(bodymodel.Error) as caught:
                    bodymodel.build(RECIPE, **{keyword: value})
                e = caught.exception
                self.assertEqual(e.kind, "input")
                self.assertEqual(e.file, "keyword " + keyword)
                self.assertIsNone(e.line)
                self.assertIn(text, e.message)
                self.assertEqual(str(e), f"keyword {keyword}: {e.message}")

    def test_negative_threads_raise_value_error(self):
        with self.assertRaises(ValueError):
            bodymodel.build(RECIPE, threads=-1)

    def test_inputs_of_the_wrong_type_raise_type_error(self):
        with self.assertRaises(TypeError):
            bodymodel.build(42)
        with self.assertRaises(TypeError):
            bodymodel.build([RECIPE, 42])


class ReleasesTheGil(unittest.TestCase):
    """Other Python threads run while a build or a write is under way."""

    def longest_pause_during(self, work):
        """Runs work() in a thread; returns how long this thread was kept from running at most,
        and how long the work took (seconds)."""
        thread = threading.Thread(target=work)
        start = last = time.perf_counter()
        longest = 0.0
        thread.start()
        while thread.is_alive():
            now = time.perf_counter()
            longest = max(longest, now - last)
            last = now
        return longest, time.perf_counter() - start

    def test_build(self):
        pause, took = self.longest_pause_during(lambda: bodymodel.build(RECIPE, threads=1))
        self.assertGreater(took, 0.05)  # long enough against Python's 5 ms switch interval
        self.assertLess(pause, took / 4)

    def test_two_builds_at_once_agree_with_one(self):
        models = [None, None]

        def build(i):
            models[i] = bodymodel.build([SAMPLE / "session.txt"], units="mm", threads=1)

        threads = [threading.Thread(target=build, args=(i,)) for i in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for m in models:
            np.testing.assert_array_equal(m.high.vertices, sample_model().high.vertices)
            np.testing.assert_array_equal(m.print_mesh.vertices, sample_model().print_mesh.vertices)

    def test_write(self):
        with tempfile.TemporaryDirectory() as tmp:
            pause, took = self.longest_pause_during(lambda: sample_model().write(pathlib.Path(tmp) / "out", threads=1))
        self.assertGreater(took, 0.05)
        self.assertLess(pause, took / 4)


class BadInput(unittest.TestCase):
    """Errors of the input become bodymodel.Error with the program's 'FILE:LINE: message'."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_a_bad_point_line_names_its_file_and_line(self):
        bad = self.dir / "bad.txt"
        bad.write_text("dorsal rail\n1.0 2.0 3.0\n1.0 2.0 abc\n")
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.build([str(bad)], units="mm")
        e = caught.exception
        self.assertIsInstance(e, Exception)
        self.assertEqual(e.kind, "input")
        self.assertEqual(e.file, str(bad))
        self.assertEqual(e.line, 3)
        self.assertIn("expected a number, found 'abc'", e.message)
        self.assertEqual(str(e), f"{bad}:3: {e.message}")

    def test_a_bad_recipe_value_names_its_line(self):
        recipe = self.dir / "recipe.toml"
        recipe.write_text(f'[input]\nfiles = ["{SAMPLE / "session.txt"}"]\n\n[outputs]\nlow = "15by6"\n')
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.build(recipe)
        self.assertEqual((caught.exception.kind, caught.exception.file, caught.exception.line),
                         ("input", str(recipe), 5))

    def test_a_missing_file_is_an_io_error(self):
        missing = self.dir / "missing.txt"
        with self.assertRaises(bodymodel.Error) as caught:
            bodymodel.build([missing])
        self.assertEqual(caught.exception.kind, "io")
        self.assertEqual(caught.exception.file, str(missing))

    def test_two_recipes_are_refused(self):
        with self.assertRaisesRegex(bodymodel.Error, "a second recipe"):
            bodymodel.build([RECIPE, RECIPE])

    def test_an_error_made_in_python_has_the_attributes(self):
        e = bodymodel.Error("something")
        self.assertEqual((str(e), e.kind, e.file, e.line, e.column), ("something", "internal", None, None, None))


class Write(unittest.TestCase):
    """Model.write: every output and the manifest listing them, as `bodymodel build` writes."""

    def test_a_folder_of_other_files_needs_force_and_keeps_them(self):
        m = sample_model()
        with tempfile.TemporaryDirectory() as tmp:
            folder = pathlib.Path(tmp) / "notes"
            folder.mkdir()
            (folder / "todo.txt").write_text("call the lab")
            with self.assertRaises(bodymodel.Error) as caught:
                m.write(folder)
            self.assertIn("is not empty and is no earlier bodymodel output", str(caught.exception))
            self.assertEqual(os.listdir(folder), ["todo.txt"])
            m.write(folder, force=True)
            self.assertEqual((folder / "todo.txt").read_text(), "call the lab")
            self.assertTrue((folder / "manifest.json").exists())
            m.write(folder)  # now an earlier output: no force needed

    def test_write_lists_the_files_in_the_manifest(self):
        m = bodymodel.build(RECIPE, formats=["obj", "stl", "step"])
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "out"
            written = m.write(out)
            self.assertEqual(written[-1], "manifest.json")
            self.assertEqual(sorted(os.listdir(out)), sorted(written))
            manifest = json.loads((out / "manifest.json").read_text())
            self.assertEqual([o["path"] for o in manifest["outputs"]], written[:-1])
            self.assertIn("low-15x6.obj", written)
            self.assertIn("print.stl", written)
            self.assertIn("surface.step", written)
            self.assertEqual(manifest["quality"], m.quality)
            # The OBJ holds the mesh the model shows.
            obj = (out / "low-15x6.obj").read_text().splitlines()
            self.assertEqual(sum(1 for line in obj if line.startswith("v ")), len(m.low.vertices))
            self.assertEqual(sum(1 for line in obj if line.startswith("f ")), len(m.low.faces))

    def test_write_to_an_unwritable_place_is_an_io_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            blocker = pathlib.Path(tmp) / "file"
            blocker.write_text("not a folder")
            with self.assertRaises(bodymodel.Error) as caught:
                sample_model().write(blocker / "out")
            self.assertEqual(caught.exception.kind, "io")


if __name__ == "__main__":
    unittest.main()
