# No learning: the quadruped studies
name: none
