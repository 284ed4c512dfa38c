# Sourced by the bench scripts that run crater, after `cd` to the checkout and setting
# `work`: the crater to run (CRATER: another build of crater; default this checkout's
# build), the work directory made, and rendering off-screen.
crater=${CRATER:-$PWD/build/app/crater}
mkdir -p "$work"
unset DISPLAY
