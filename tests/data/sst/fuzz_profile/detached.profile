# A weakly attached, independent dog: calm, friendly with anyone, hardly minds the owner leaving.
name        detached-independent
description Weakly attached dog: explores and plays regardless of who is in the room
anxiety     0.2
acceptance  0.8
attachment  0.15
