#!/bin/bash
# Time from launching the TUI to its first question on screen, as a person sees it:
# a real terminal (tmux), polling what the pane shows. Needs tmux and the project's .venv.
#   tools/tui_first_prompt.sh [ITR TUI ARGS...]        (WIDTH/HEIGHT set the terminal size)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
name=itr-first-prompt-$$
tmux new-session -d -s "$name" -x "${WIDTH:-120}" -y "${HEIGHT:-36}"
trap 'tmux kill-session -t "$name" 2>/dev/null || true' EXIT
# a person types the command into a shell that is ready: wait for its prompt before timing
tmux send-keys -t "$name" "cd '$here' && echo shell-ready" Enter
for _ in $(seq 1 200); do
  tmux capture-pane -t "$name" -p | grep -q "^shell-ready" && break
  sleep 0.02
done
tmux send-keys -t "$name" "clear" Enter
sleep 0.2
start=$(date +%s.%N)
tmux send-keys -t "$name" "COLORTERM=truecolor .venv/bin/itr tui $*" Enter
for _ in $(seq 1 200); do
  if tmux capture-pane -t "$name" -p | grep -q "robot:"; then
    end=$(date +%s.%N)
    python3 -c "print(f'first prompt after {$end - $start:.2f} s')"
    exit 0
  fi
  sleep 0.02
done
echo "no prompt within 10 s" >&2
exit 1
