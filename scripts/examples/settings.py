"""Where the examples go and the units every one of them shares."""
import os


ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
ASSETS = os.path.join(ROOT, "assets")
FPS = 24
G = 9.81  # m/s², so that the bounces read as real-world timing
