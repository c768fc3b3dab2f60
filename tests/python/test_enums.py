"""The module's enums are the name tables of scene/names.h and
cage/scheme_names.h, read here from the headers themselves: every name of every
table is a member of the module's enum, and every member is a name of the
table (or one of the few values a table cannot hold, listed below)."""
import os
import re
import unittest

import squashpose as sp
from support import SOURCE_DIR

TABLE_HEADERS = ["scene/names.h", "cage/scheme_names.h"]
# The C++ enum a table names -> the module's enum, where they differ.
MODULE_ENUM = {"InstanceShape": "InstanceKind", "VelocityDifference": "Difference"}
# Members spelled otherwise than upper-casing the table name (python/bind_enums.h says why).
SPELLINGS = {"catmark": "CATMULL_CLARK", "deltas": "DELTA"}
# Values a table has no name for: an explicit normalisation is written as its array of scales.
NOT_IN_TABLES = {"Normalisation": {"EXPLICIT"}}

TABLE = re.compile(r"inline constexpr std::array<[\w<>]+, \d+> (k\w+Names) = \{\{(.*?)\}\};", re.S)
ROW = re.compile(r'\{"([^"]+)",\s*(\w+)::(\w+)')


def tables():
    """{C++ enum: [table names]} for every table of enumerated values."""
    found = {}
    for header in TABLE_HEADERS:
        with open(os.path.join(SOURCE_DIR, header)) as f:
            text = f.read()
        for _, body in TABLE.findall(text):
            for name, enum, _ in ROW.findall(body):
                found.setdefault(enum, []).append(name)
    return found


def member(table_name):
    return SPELLINGS.get(table_name, table_name.upper().replace("-", "_"))


class EnumsAreTheTables(unittest.TestCase):
    def test_the_tables_are_found(self):
        found = tables()
        for enum in ("Interpolation", "WeightMode", "TrackerKind", "Normalisation", "CarrierKind", "LatticeBasis",
                     "InstanceShape", "FeatureKind", "Scheme"):
            self.assertIn(enum, found)
        self.assertIn("monotone", found["Interpolation"])

    def test_every_table_name_is_a_member_and_every_member_a_table_name(self):
        for enum, names in tables().items():
            with self.subTest(enum=enum):
                module_enum = getattr(sp, MODULE_ENUM.get(enum, enum), None)
                self.assertIsNotNone(module_enum, f"the module has no enum for {enum}'s table")
                expected = {member(n) for n in names} | NOT_IN_TABLES.get(enum, set())
                self.assertEqual(set(module_enum.__members__), expected)

    def test_monotone_interpolation_drives_a_channel(self):
        scene = sp.Scene(sp.Cage([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [3], [0, 1, 2]), frames=(1, 3))
        scene.set_channel("c", [1, 2, 3], [0.0, 1.0, 1.0], sp.Interpolation.MONOTONE)
        self.assertEqual(scene.channel("c")[2], sp.Interpolation.MONOTONE)
        self.assertIn('"interpolation": "monotone"', scene.to_json())


if __name__ == "__main__":
    unittest.main()
