# gpio-sim in the guest kernel with the gpiod tools only: a button line and an LED
# line, seen through the GPIO character device and checked through gpio-sim's sysfs.
. /vmtests/lib.sh
. /vmtests/gpio.sh

sim_chip_remove vmt-k
if ! sim_chip vmt-k button led; then
  fail "gpio: gpio-sim chip did not come up"
  exit 0
fi
pass "gpio: gpio-sim chip $SIM_CHIP live"
check "gpio: line names visible to gpiofind" test "$(gpiofind led)" = "$SIM_CHIP 1"

# Button wired active-low: idle pulled up, a press pulls the line down.
sim_pull 0 pull-up
check "gpio: idle button reads 1 via gpioget" test "$(gpioget "$SIM_CHIP" 0)" = 1
gpiomon --num-events=1 --falling-edge "$SIM_CHIP" 0 >/tmp/gpiomon.log 2>&1 &
mon=$!
bg_track $mon
wait_for 10 sh -c "gpioinfo $SIM_CHIP | grep -q 'line   0:.*\"gpiomon\"'" ||
  fail "gpio: gpiomon never requested the button line"
sim_pull 0 pull-down
if wait_gone 10 pid_alive $mon && grep -q 'FALLING EDGE' /tmp/gpiomon.log; then
  pass "gpio: button press seen by gpiomon as a falling edge"
else
  fail "gpio: gpiomon saw no falling edge: $(cat /tmp/gpiomon.log)"
fi

# LED: driven high while a consumer holds the line, back to its pull when released.
gpioset --mode=signal "$SIM_CHIP" 1=1 &
set_pid=$!
bg_track $set_pid
if wait_for 10 sim_is 1 1; then pass "gpio: gpioset drives the LED line high (sysfs value 1)"; else fail "gpio: LED sysfs value $(sim_value 1), want 1"; fi
kill $set_pid
wait $set_pid 2>/dev/null
if wait_for 10 sim_is 1 0; then pass "gpio: released LED line returns to its pull-down"; else fail "gpio: released LED value $(sim_value 1)"; fi
sim_chip_remove vmt-k
