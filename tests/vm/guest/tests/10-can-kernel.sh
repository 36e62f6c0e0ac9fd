# SocketCAN in the guest kernel with can-utils only: proves vcan, can-raw and the
# tools work before the bridge is involved.
. /vmtests/lib.sh

if ! ip link show vcan0 >/dev/null 2>&1; then
  ip link add dev vcan0 type vcan
fi
check "can: vcan0 created and up" ip link set vcan0 up

# The listener probe must see the difference, or the waits below mean nothing.
if can_listening vcan0; then fail "can: a listener on vcan0 before candump started"; else pass "can: no listener on vcan0 before candump"; fi
# candump -L prints "(time) vcan0 ID#DATA"; -n 3 exits after three frames.
candump -L -n 3 vcan0 >/tmp/can-k.log 2>&1 &
dump=$!
bg_track $dump
wait_for 10 can_listening vcan0 || fail "can: candump never bound to vcan0: $(cat /proc/net/can/rcvlist_all)"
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

# The DBC decoder the bridge tests rely on, checked on frames with known values:
# Intel and Motorola order, signed, factor/offset, a 4-bit field, a 29-bit id.
candump -L -n 3 vcan0 >/tmp/can-dbc.log 2>&1 &
dump=$!
bg_track $dump
wait_for 10 can_listening vcan0
cansend vcan0 123#3412F6FF14500000
cansend vcan0 1123ABCD#BEEFFFF0
cansend vcan0 456#00
wait_gone 10 pid_alive $dump
got=$(awk -f /vmtests/dbc-decode.awk /vmtests/fixtures/test.dbc /tmp/can-dbc.log | tr '\n' ';')
want="123 VMT_Intel U16=4660 S16=-0.1 U8=20 Nib=5;1123ABCD VMT_Motorola_Ext BE16=48879 BE12=-1;"
if [ "$got" = "$want" ]; then pass "can: DBC decoder reads known frames right"; else fail "can: DBC decoder gave '$got', want '$want'"; fi
