# Phase resetting, eq. 7-8: reset when the GRF rises through threshold·mg/4
name: pr
threshold: 0.64
