(define (problem step_3) (:domain micro))
