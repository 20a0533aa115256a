# Named parameter profiles: each is a set of node.param overrides on top of params.yaml,
# selected with `--profile NAME` (campaign, headless runner). Our choices are the default
# (params.yaml); these profiles bring back the paper's printed choices, one at a time or all.
paper_avoidance:          # eqs. (32)-(33) as printed (the moving potential divided by f)
  potential_guidance:
    avoidance_mode: paper
