"""Planning: OMPL RRT-Connect in joint space and the full grasp-plan pipeline."""
