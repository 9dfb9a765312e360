# Thin process mains (added with the area mission).
