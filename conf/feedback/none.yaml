# Open loop: no feedback
name: none
