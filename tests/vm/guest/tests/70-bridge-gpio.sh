# The bridge's libgpiod code on a gpio-sim chip: the button line (active low, pull
# up) and the LED line are requested through the character device, the LED is
# driven (checked through gpio-sim's sysfs value), a button press is seen.
. /vmtests/lib.sh
. /vmtests/gpio.sh
. /vmtests/bridge.sh

CHECKS="gpio-bridge: bridge holds the button and LED lines
gpio-bridge: bridge drives the LED (sysfs value changes)
gpio-bridge: bridge sees a button press
gpio-bridge: lines released on exit"
skip_unless_built "$CHECKS" glovebridge || exit 0

sim_chip_remove vmt-b
sim_chip vmt-b button led || { fail "gpio-bridge: gpio-sim chip did not come up"; exit 0; }
sim_pull 0 pull-up

bridge_start bgpio "board vm-gpio
description qemu guest: synthetic hand, button and LED on gpio-sim
source sim-synthetic rate_hz=75 noise_deg=0.5 period_s=2.0
sink json
gpio button chip=$SIM_CHIP line=button active_low=yes bias=pull-up debounce_ms=20
gpio led chip=$SIM_CHIP line=led"

held() { gpioinfo "$SIM_CHIP" | grep -q "line   $1:.*\"glovebridge\""; }
if wait_for 10 held 0 && held 1; then
  pass "gpio-bridge: bridge holds the button and LED lines"
else
  fail "gpio-bridge: bridge holds the button and LED lines: $(gpioinfo "$SIM_CHIP" | tr '\n' '|'); $(bridge_err bgpio)"
fi

# Whatever pattern the LED shows, within 3 s it must have been both on and off,
# or at least have been driven away from its pull-down (steady on).
seen0=0
seen1=0
i=0
while [ $i -lt 60 ]; do
  case $(sim_value 1) in 0) seen0=1 ;; 1) seen1=1 ;; esac
  [ $seen0 = 1 ] && [ $seen1 = 1 ] && break
  sleep 0.05
  i=$((i + 1))
done
if [ $seen1 = 1 ]; then pass "gpio-bridge: bridge drives the LED (seen on=$seen1 off=$seen0)"; else fail "gpio-bridge: LED never on in 3 s"; fi

# A press: the line is pulled down for 300 ms (well over the debounce), released.
lines_before=$(wc -l </tmp/bgpio.err)
sim_pull 0 pull-down
sleep 0.3
sim_pull 0 pull-up
pressed() { tail -n +$((lines_before + 1)) /tmp/bgpio.err | grep -qi 'button'; }
if wait_for 5 pressed; then
  pass "gpio-bridge: bridge sees a button press ($(tail -n +$((lines_before + 1)) /tmp/bgpio.err | grep -i button | head -n1))"
else
  fail "gpio-bridge: bridge sees a button press: nothing about the button on stderr: $(bridge_err bgpio)"
fi

bridge_stop
if ! held 0 && ! held 1; then pass "gpio-bridge: lines released on exit"; else fail "gpio-bridge: lines still held after exit"; fi
sim_chip_remove vmt-b
