# The button and LED code (hal/inputs, libgpiod v1) on a gpio-sim chip, through
# glovebridge-probe: debounced presses from edges made with gpio-sim's pull, a
# glitch shorter than the debounce ignored, LED patterns checked through the
# line's simulated value in sysfs.
. /vmtests/lib.sh
. /vmtests/gpio.sh
. /vmtests/bridge.sh

CHECKS="gpio-input: button presses seen, debounced, glitch ignored
gpio-input: LED steady on while capturing
gpio-input: LED blinks in the running pattern
gpio-input: lines released at exit"
skip_unless_built "$CHECKS" glovebridge-probe || exit 0
sim_chip_remove vmt-p
sim_chip vmt-p button led || { fail "gpio-input: gpio-sim chip did not come up"; exit 0; }
sim_pull 0 pull-up
held() { gpioinfo "$SIM_CHIP" | grep -q "line   $1:.*\"glovebridge\""; }

glovebridge-probe button --gpio "button chip=$SIM_CHIP line=button active_low=yes bias=pull-up debounce_ms=30" \
  --presses 2 --timeout-ms 15000 >/tmp/pbtn.jsonl 2>/tmp/pbtn.err &
probe=$!
bg_track $probe
wait_for 10 held 0
sleep 0.3
# A glitch: down and up again within a few milliseconds (two builtin writes).
echo pull-down >"$SIM_SYSFS/sim_gpio0/pull"
echo pull-up >"$SIM_SYSFS/sim_gpio0/pull"
sleep 0.3
glitch_presses=$(grep -c '"event":"press"' /tmp/pbtn.jsonl)
# Two real presses, 200 ms down each.
for i in 1 2; do
  sim_pull 0 pull-down
  sleep 0.2
  sim_pull 0 pull-up
  sleep 0.3
done
wait_gone 10 pid_alive $probe
wait $probe
rc=$?
presses=$(grep -c '"event":"press"' /tmp/pbtn.jsonl)
releases=$(grep -c '"event":"release"' /tmp/pbtn.jsonl)
if [ $rc = 0 ] && [ "$glitch_presses" = 0 ] && [ "$presses" = 2 ] && [ "$releases" -ge 1 ]; then
  pass "gpio-input: button presses seen, debounced, glitch ignored ($presses presses, $releases releases)"
else
  fail "gpio-input: button presses: exit $rc, $glitch_presses after the glitch, $presses presses, $releases releases: $(tr '\n' ' ' </tmp/pbtn.jsonl) $(cat /tmp/pbtn.err)"
fi

# sample_led SECONDS: prints "on off" counts of the LED value sampled every 20 ms
# (builtins only: a fork costs tens of milliseconds under TCG).
sample_led() {
  local n=$(($1 * 50)) on=0 off=0
  while [ $n -gt 0 ]; do
    if sim_is 1 1; then on=$((on + 1)); else off=$((off + 1)); fi
    read -t 0.02 _ <>/tmp/led.tick
    n=$((n - 1))
  done
  echo "$on $off"
}
[ -p /tmp/led.tick ] || mkfifo /tmp/led.tick

glovebridge-probe led --gpio "led chip=$SIM_CHIP line=led" --pattern capturing --duration-ms 2500 >/tmp/pled.jsonl 2>&1 &
probe=$!
bg_track $probe
wait_for 10 held 1
set -- $(sample_led 1)
if [ "$1" -gt 0 ] && [ "$2" = 0 ]; then pass "gpio-input: LED steady on while capturing ($1 samples on)"; else fail "gpio-input: LED while capturing: $1 on, $2 off samples"; fi
wait $probe

glovebridge-probe led --gpio "led chip=$SIM_CHIP line=led" --pattern running --duration-ms 4000 >/tmp/pled2.jsonl 2>&1 &
probe=$!
bg_track $probe
wait_for 10 held 1
set -- $(sample_led 3)
# "running" is a short blink each second: mostly off, on now and then.
if [ "$1" -gt 0 ] && [ "$2" -gt "$1" ]; then pass "gpio-input: LED blinks in the running pattern ($1 on, $2 off samples in 3 s)"; else fail "gpio-input: LED running pattern: $1 on, $2 off samples in 3 s"; fi
wait $probe
if ! held 0 && ! held 1; then pass "gpio-input: lines released at exit"; else fail "gpio-input: lines still held: $(gpioinfo "$SIM_CHIP" | tr '\n' '|')"; fi
sim_chip_remove vmt-p
