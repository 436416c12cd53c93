/* Nested SELECT, IF in WHEN, DO in OTHERWISE */
do n = 1 to 6
  select
    when n < 3 then
      if n = 1 then say n 'one'
      else say n 'two'
    when n = 3 then select
        when n // 2 = 1 then say n 'odd three'
        otherwise say 'never'
      end
    otherwise
      do k = 1 to 2
        say n 'other' k
      end
      if n = 6 then say 'last'
  end
end
