"""cpgexp: reproducible CPG + sensory-feedback locomotion experiments in PyBullet."""

__version__ = "0.1.0"
