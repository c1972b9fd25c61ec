format: foon-action-contexts
version: 1
contexts:
  - previous: "(pick-from-cell salt_shaker cell_1_1)"
    current: "(place-small salt_shaker cell_1_3)"
    next: null
    signature:
      previous: {name: pick-from-cell, classes: [small, cell-small], offset: [0, -2]}
      current: {name: place-small, classes: [small, cell-small], offset: null}
      next: null
    target: cell_1_3
    segments:
      - label: approach
        gripper_after: open
        hold_s: 0.5
        dmp:
          gains: {alpha_z: 25, beta_z: 6.25, alpha_x: 4.6}
          duration_s: 1.5
          centres: [1, 0.1]
          widths: [2, 3]
          position_weights:
            - [0.1, 0.2]
            - [0.3, 0.4]
            - [0.5, 0.6]
          orientation_weights: [[0, 0], [0, 0], [0, 0]]
          start_position_m: [0, 0, 0.2]
          goal_position_m: [0, 0, 0.05]
          start_orientation: [0, 1, 0, 0]
          goal_orientation: [0, 1, 0, 0]
    rhythm:
      after_segment: 0
      duration_s: 3
      dmp:
        gains: {alpha_z: 25, beta_z: 6.25, alpha_x: 4.6}
        period_s: 1
        width: 2.5
        centres: [0, 3.14]
        weights: [[1, 2], [3, 4], [5, 6]]
        anchor: [0, 0, 0.1]
