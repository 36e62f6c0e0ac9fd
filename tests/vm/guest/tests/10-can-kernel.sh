# SocketCAN in the guest kernel with can-utils only: proves vcan, can-raw and the
# tools work before the bridge is involved.
. /vmtests/lib.sh

if ! ip link show vcan0 >/dev/null 2>&1; then
  ip link add dev vcan0 type vcan
fi
check "can: vcan0 created and up" ip link set vcan0 up

# candump -L prints "(time) vcan0 ID#DATA"; -n 3 exits after three frames.
candump -L -n 3 vcan0 >/tmp/can-k.log 2>&1 &
dump=$!
bg_track $dump
# A raw socket bound to vcan0 shows up in the receive lists once candump listens.
wait_for 10 grep -q vcan0 /proc/net/can/rcvlist_all || fail "can: candump never bound to vcan0"
cansend vcan0 123#DEADBEEF
cansend vcan0 5A1#1122334455667788
cansend vcan0 1F334455#01
wait_gone 10 pid_alive $dump
got=$(sed 's/^([0-9.]*) //' /tmp/can-k.log | tr '\n' ' ')
want="vcan0 123#DEADBEEF vcan0 5A1#1122334455667788 vcan0 1F334455#01 "
if [ "$got" = "$want" ]; then pass "can: cansend -> candump, 3 frames intact"; else fail "can: candump got '$got', want '$want'"; fi

ip link set vcan0 down
if cansend vcan0 123#00 2>/dev/null; then fail "can: cansend on a down vcan0 succeeded"; else pass "can: vcan0 down refuses frames"; fi
ip link set vcan0 up
check "can: vcan0 up again carries frames" cansend vcan0 123#00
