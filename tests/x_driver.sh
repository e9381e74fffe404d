#!/bin/sh
# Runs a sample on the current X display, waits for its window to be mapped, then acts on it
# from outside, as a user or the system would, and exits with the sample's own status.
#
#   x_driver.sh ACTION SAMPLE [ARGS...]
#
# ACTION is key:NAME (an X key event to the window, e.g. key:Escape), signal:NAME (kill -NAME
# the sample, e.g. signal:TERM), close:HELPER (HELPER sends WM_DELETE_WINDOW, which is what a
# window manager's close button does), resize:W,H (the window resized from outside; a second
# later F12, and a second after that Escape), hold:KEY,KEY (each key held down for 1 s, long
# enough for the X server to repeat it, then Escape), escape-after-click:X,Y (once the title
# shows a frame time, a click there, then Escape, and "running after Escape" if the sample still
# is two seconds later, then Escape again, and "running after a second Escape" likewise),
# play:STEPS (once the title shows a frame time, the steps, separated by ';': click X,Y,
# ctrl-click X,Y (which opens a slider for typing), keys KEY... (xdotool's key names, tapped as
# fast typing does, 12 ms apart), keys-click X,Y KEY... (the keys back to back, then at once a click); a
# second later Escape, and "running after Escape" as above),
# hide:SECONDS (once the title shows a frame time, a second later the window unmapped, as
# another client may, for SECONDS, then mapped again, and "mapped again while running" if the
# sample still runs; it is to exit by itself),
# resize-drawn:W,H (once the title shows a frame time, a second later the window resized from
# outside, and two seconds after that Escape), idle:SECONDS (once the title shows a frame time,
# half a second later the bytes the sample writes over SECONDS, from /proc, printed as
# "bytes written: N", then Escape: lavapipe presents to X11 by writing the frame's pixels to
# the server's socket, so this counts the frames drawn), idle-typing:X,Y,SECONDS (the same once
# a ctrl-click at X,Y has opened a field for typing and the pointer has left the window; then
# Escape twice),
# idle-hover:X,Y,SECONDS (once the title shows a frame time, the pointer moved to X,Y and held
# there; from a fifth of a second later, the bytes written over SECONDS as above, then over the
# next half second as "bytes written after: N"; then Escape)
# hold-idle:KEY,SECONDS (once the title shows a frame time, KEY held down; from a second later,
# when the X server repeats it, the bytes written over SECONDS as above; then KEY let go, Escape)
# or xdotool:COMMAND (once the title shows a frame time, xdotool COMMAND WINDOW, e.g.
# xdotool:windowclose, another client destroying the window). The sample is killed after 60 s,
# so a sample that ignores the action fails its test instead of hanging it.
set -u
action=$1
shift
# With SIGINT as a terminal's foreground process has it: sh ignores it in an asynchronous
# command, and the sample would keep it ignored.
env --default-signal=INT "$@" &
pid=$!
# The watchdog exits within a second of the sample, and holds none of its output pipes open.
(
    waited=0
    while kill -0 "$pid" 2>/dev/null; do
        [ $waited -ge 60 ] && kill -KILL "$pid"
        sleep 1
        waited=$((waited + 1))
    done
) >/dev/null 2>&1 &
# What the sample has written: its frames, which lavapipe presents as pixels on the X socket.
written() { awk '/^wchar:/ { print $2 }' "/proc/$pid/io"; }
# What it writes over SECONDS ($1), said as "bytes written[ WHEN]: N" (WHEN is $2).
say_written() {
    before=$(written)
    sleep "$1"
    echo "bytes written${2:+ $2}: $(($(written) - before))"
}
# The frame time in the title: frames are being drawn, the overlay's panel among them (which
# shows the frame time too, so its layout is final).
wait_for_frame_time() {
    tries=0
    until xdotool getwindowname "$window" 2>/dev/null | grep -q ' ms$' || [ $tries -ge 150 ]; do
        sleep 0.2
        tries=$((tries + 1))
    done
}
# Escape, then "running after WHEN" if the sample has not exited two seconds later.
escape() {
    xdotool key --window "$window" Escape
    tries=0
    while kill -0 "$pid" 2>/dev/null && [ $tries -lt 10 ]; do
        sleep 0.2
        tries=$((tries + 1))
    done
    kill -0 "$pid" 2>/dev/null && echo "running after $1"
}
window=$(timeout 60 xdotool search --sync --pid "$pid" 2>/dev/null | head -n 1)
echo "window title: $(xdotool getwindowname "$window" 2>/dev/null)"
case $action in
key:*) xdotool key --window "$window" "${action#key:}" ;;
signal:*) kill -s "${action#signal:}" "$pid" ;;
close:*) "${action#close:}" "$window" ;;
resize:*)
    size=${action#resize:}
    xdotool windowsize "$window" "${size%,*}" "${size#*,}"
    sleep 1
    xdotool key --window "$window" F12
    sleep 1
    xdotool key --window "$window" Escape
    ;;
hold:*)
    for key in $(echo "${action#hold:}" | tr , ' '); do
        xdotool keydown --window "$window" "$key"
        sleep 1
        xdotool keyup --window "$window" "$key"
    done
    sleep 0.5
    xdotool key --window "$window" Escape
    ;;
escape-after-click:*)
    at=${action#escape-after-click:}
    wait_for_frame_time
    xdotool mousemove --window "$window" "${at%,*}" "${at#*,}" click 1
    sleep 1
    escape Escape && escape "a second Escape"
    kill -TERM "$pid" 2>/dev/null
    ;;
play:*)
    wait_for_frame_time
    echo "${action#play:}" | tr ';' '\n' | while read -r verb args; do
        case $verb in
        click) xdotool mousemove --window "$window" "${args%,*}" "${args#*,}" click 1 ;;
        ctrl-click)
            xdotool mousemove --window "$window" "${args%,*}" "${args#*,}" \
                keydown ctrl click 1 keyup ctrl
            ;;
        keys)
            # shellcheck disable=SC2086 # one argument per key
            xdotool key --window "$window" $args
            ;;
        keys-click)
            at=${args%% *}
            # shellcheck disable=SC2086
            xdotool key --delay 0 --window "$window" ${args#* }
            xdotool mousemove --window "$window" "${at%,*}" "${at#*,}" click 1
            ;;
        *) echo "x_driver.sh: unknown play step '$verb'" >&2 ;;
        esac
        sleep 0.3
    done
    sleep 1
    escape Escape
    kill -TERM "$pid" 2>/dev/null
    ;;
hide:*)
    wait_for_frame_time
    sleep 1
    xdotool windowunmap "$window"
    sleep "${action#hide:}"
    xdotool windowmap "$window" 2>/dev/null
    kill -0 "$pid" 2>/dev/null && echo "mapped again while running"
    ;;
resize-drawn:*)
    size=${action#resize-drawn:}
    wait_for_frame_time
    sleep 1
    xdotool windowsize "$window" "${size%,*}" "${size#*,}"
    sleep 2
    xdotool key --window "$window" Escape
    ;;
idle:* | idle-typing:*)
    args=${action#*:}
    wait_for_frame_time
    if [ "${action%%:*}" = idle-typing ]; then
        at=${args%,*}
        args=${args##*,}
        xdotool mousemove --window "$window" "${at%,*}" "${at#*,}" keydown ctrl click 1 keyup ctrl
        sleep 0.3
        xdotool mousemove 1023 767
    fi
    sleep 0.5
    say_written "$args"
    xdotool key --window "$window" Escape
    [ "${action%%:*}" = idle-typing ] && sleep 0.3 && xdotool key --window "$window" Escape
    ;;
idle-hover:*)
    args=${action#*:}
    at=${args%,*}
    wait_for_frame_time
    sleep 0.5
    xdotool mousemove --window "$window" "${at%,*}" "${at#*,}"
    sleep 0.2
    say_written "${args##*,}"
    say_written 0.5 after
    xdotool key --window "$window" Escape
    ;;
hold-idle:*)
    args=${action#*:}
    wait_for_frame_time
    sleep 0.5
    xdotool keydown --window "$window" "${args%,*}"
    sleep 1
    say_written "${args##*,}"
    xdotool keyup --window "$window" "${args%,*}"
    sleep 0.3
    xdotool key --window "$window" Escape
    ;;
xdotool:*)
    # On a window that draws: killed while the sample still sets up its surface, the connection
    # takes lavapipe down inside vkGetPhysicalDeviceSurfaceSupportKHR (a null dereference).
    wait_for_frame_time
    xdotool "${action#xdotool:}" "$window"
    ;;
*) echo "x_driver.sh: unknown action $action" >&2 ;;
esac
wait "$pid"
status=$?
# What a run leaves on the X server reaches the next test's window: xdotool sends a key to the
# window under the pointer through XTEST, as a real key, so a sample that quits on the press
# leaves the key down, and the server would go on repeating it; and a window mapped under the
# pointer's last click has its overlay hovered (which then takes the scroll wheel).
xdotool keyup Escape mousemove 1023 767 2>/dev/null
exit $status
