# The golden cases, read by make_goldens.sh and by tests/golden/CMakeLists.txt (one list a line).
GOLDEN_PROBLEMS=(gripper_pomdp gripper_maze gripper_large_maze wam_wall)
GOLDEN_PLANNERS=(cerrt rrt cet ceet concerrt concerrt_strict concet conceet)
GOLDEN_SEEDS=(1 2)
GOLDEN_ITERATIONS=(gripper_pomdp:1500 gripper_maze:1500 gripper_large_maze:1500 wam_wall:300)
