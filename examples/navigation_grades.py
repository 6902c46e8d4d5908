"""Sensor grade against tracking: each navigation mission flown on the truth and on each grade's
estimate, three sensor seeds each (docs/navigation.md, the table there).

    python examples/navigation_grades.py
"""

from auvguide.compare.grades import grade_rows, grade_table
from auvguide.missions import Mission

MISSIONS = {
    "bluerov2-inspection-nav": ("truth", "rov-mems", "rov-tactical"),
    "case1-nav": ("truth", "auv-mems", "auv-tactical"),
    "remus100-alos-nav": ("truth", "auv-mems", "auv-tactical"),
}


def main(seeds=(1, 2, 3)):
    for name, suites in MISSIONS.items():
        print(f"\n{name}\n")
        print(grade_table(grade_rows(Mission.builtin(name), suites, seeds)))


if __name__ == "__main__":
    main()
