#!/bin/sh
# A misbehaving optimiser plugin for the fault tests (tests/external_plugins.rs): it speaks
# just enough of the protocol (docs/protocol.md) to reach the fault named by $1, with
# canned replies for a 2-D problem in [-5, 5]^2. The modes:
#   good            a correct plugin (random points from a counter: deterministic)
#   hang-start      never answers `start`
#   hang-ask        answers 3 asks, then never answers
#   crash           exits with status 1 at the 3rd ask
#   early-exit      exits with status 0 at the 3rd ask
#   garbage         answers the 3rd ask with a line that is not JSON
#   wrong-count     answers an ask with 2 ids for 1 point
#   wrong-dim       answers an ask with a point of 3 coordinates
#   out-of-bounds   answers an ask with a point outside the box
#   nan             answers an ask with a point holding a non-number
#   slow            answers every message after 0.3 s
#   memory          allocates without end at the 3rd ask
#   grandchild      starts a sleeping grandchild (its pid in $OPTBENCH_TEST_PIDS), then crashes
#   closes          closes its reply channel at the 3rd ask and keeps running
#   huge-line       answers the 3rd ask with a line of 80 MiB
#   protocol-2      says it speaks protocol 2
#   error           answers `start` with an error message of kind invalid_params
#   leak            reusable; its points depend on its seed and on the first seed its
#                   process ran (state kept across runs: plugin check must catch it)
#   slow-exit       exits 3 s after its channel closes (after a complete run)
#   chatty          prints 3 MiB to stderr at its first ask
#   long-valid      answers its first ask with a valid reply padded to 60 MiB by spaces
#   deaf            ignores SIGTERM and never answers its 3rd ask
#   check           says it can `check`: x = 1 passes, any other x is refused
# With $OPTBENCH_TEST_PIDS set, every process it starts (itself included) appends its pid
# there, so a test can check that none is left behind. $FAULT_VERSION is the version its
# hello reports (default 1). With $OPTBENCH_TEST_REQUESTS set, it appends every request
# there. It ignores its seed: `optbench plugin check` must say so.
mode=$1
n=0
pids=${OPTBENCH_TEST_PIDS:-/dev/null}
echo $$ >> "$pids"
reply() { printf '%s\n' "$1" >&4; }
pause() { sleep 600 & echo $! >> "$pids"; wait $!; }
while IFS= read -r line <&3; do
  [ -n "$OPTBENCH_TEST_REQUESTS" ] && printf '%s\n' "$line" >> "$OPTBENCH_TEST_REQUESTS"
  case "$line" in
    *'"type":"hello"'*)
      v=1; [ "$mode" = protocol-2 ] && v=2
      caps='"reusable":false'
      [ "$mode" = leak ] && caps='"reusable":true'
      [ "$mode" = check ] && caps='"reusable":false,"check":true'
      reply '{"type":"hello","protocol":'$v',"name":"fault-'"$mode"'","version":"'"${FAULT_VERSION:-1}"'","params":{"x":1},"capabilities":{'"$caps"'}}' ;;
    *'"type":"check"'*)
      case "$line" in
        *'"x":1}'*) reply '{"type":"checked"}' ;;
        *) reply '{"type":"error","kind":"invalid_params","message":"x must be 1"}' ;;
      esac ;;
    *'"type":"start"'*)
      case "$mode" in
        hang-start) pause ;;
        error) reply '{"type":"error","kind":"invalid_params","message":"x must be 2"}'; continue ;;
      esac
      [ "$mode" = slow ] && sleep 0.3
      n=0
      seed=${line##*'"seed32":'}; seed=${seed%%[!0-9]*}
      first=${first:-$seed}
      reply '{"type":"started","config":{"x":1},"library_seed":0}' ;;
    *'"type":"ask"'*)
      n=$((n + 1))
      [ "$mode" = slow ] && sleep 0.3
      if [ "$n" -ge 3 ]; then
        case "$mode" in
          hang-ask) pause ;;
          crash) echo "fault.sh: crashing on purpose" >&2; exit 1 ;;
          early-exit) exit 0 ;;
          garbage) reply 'this is not JSON'; continue ;;
          memory) x=a; while :; do x="$x$x"; done ;;
          grandchild)
            sleep 600 &
            echo $! >> "$pids"
            exit 1 ;;
          closes) exec 4>&-; pause ;;
          huge-line) head -c 83886080 /dev/zero | tr '\0' 'a' >&4; continue ;;
          deaf) trap '' TERM; pause ;;
        esac
      fi
      if [ "$n" -eq 1 ]; then
        case "$mode" in
          chatty) head -c 3145728 /dev/zero | tr '\0' 'x' >&2 ;;
          long-valid)
            { printf '{"type":"points","ids":[1],"points":[[0.1,-0.1]]'
              head -c 62914560 /dev/zero | tr '\0' ' '
              printf '}\n'; } >&4
            continue ;;
        esac
      fi
      case "$mode" in
        wrong-count) reply '{"type":"points","ids":[0,1],"points":[[0.5,0.5]]}' ;;
        wrong-dim) reply '{"type":"points","ids":[0],"points":[[0.5,0.5,0.5]]}' ;;
        out-of-bounds) reply '{"type":"points","ids":[0],"points":[[0.5,7.5]]}' ;;
        nan) reply '{"type":"points","ids":[0],"points":[[0.5,null]]}' ;;
        leak)
          reply '{"type":"points","ids":['$n'],"points":[[0.'$((first % 9000 + 1000))$n',-0.'$((seed % 9000 + 1000))']]}' ;;
        *) reply '{"type":"points","ids":['$n'],"points":[[0.'$n',-0.'$n']]}' ;;
      esac ;;
    *'"type":"tell"'*)
      [ "$mode" = slow ] && sleep 0.3
      reply '{"type":"ok"}' ;;
    *'"type":"stop"'*) reply '{"type":"stopped"}' ;;
    *) reply '{"type":"error","kind":"internal","message":"unknown message"}' ;;
  esac
done
[ "$mode" = slow-exit ] && sleep 3
exit 0
