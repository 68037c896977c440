"""The quadruped's world on each physics engine (pybullet.py, mujoco.py): the primitives of
quadruped.model.QuadrupedEngine that quadruped.world.Quadruped puts the World contract over."""
