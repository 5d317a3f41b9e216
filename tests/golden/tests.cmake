# Golden pixels: every scene renders to the decoded pixels recorded from the v0.1 tag
# (tests/golden/pixel_hashes.txt, made by scripts/pixel-hashes.sh with v0.1's glint).
# Regenerate only on purpose, from a build whose images were reviewed.
glint_add_script_test(NAME golden_pixel_hashes LABELS golden SCRIPT scripts/pixel-hashes.sh
  ARGS $<TARGET_FILE:glint> --check ${CMAKE_CURRENT_SOURCE_DIR}/tests/golden/pixel_hashes.txt
  TIMEOUT 300)
