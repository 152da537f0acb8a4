# A dog unfriendly towards strangers: attached to the owner, avoids play and contact with the stranger.
name        stranger-averse
description Attached dog that does not accept the stranger
anxiety     0.4
acceptance  0.1
attachment  0.7
