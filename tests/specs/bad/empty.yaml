# Empty: nothing but this comment, so there is no spec at all.
